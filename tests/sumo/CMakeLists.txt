crossroads_unit_test(sumo SOURCES test_sumo.cpp test_xml.cpp LIBS crossroads_sumo crossroads_test_support)
