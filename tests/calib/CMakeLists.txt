crossroads_unit_test(calib SOURCES test_drivers.cpp test_calibrate.cpp
  LIBS crossroads_calib crossroads_test_support pugixml::pugixml nlohmann_json::nlohmann_json)
