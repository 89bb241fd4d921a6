crossroads_unit_test(format SOURCES test_format.cpp LIBS crossroads_format pugixml::pugixml crossroads_test_support)
