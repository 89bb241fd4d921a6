crossroads_unit_test(geh SOURCES test_geh.cpp test_counter.cpp test_report.cpp test_diagnosis.cpp
  LIBS crossroads_geh crossroads_test_support pugixml::pugixml nlohmann_json::nlohmann_json)
