# Calibration: the route flows corrected round by round against geh-report's comparison, and the
# drivers calibrated to a saturation flow.
crossroads_module(calib
  SOURCES calibrate.cpp drivers.cpp
  DEPS crossroads_geh crossroads_demand crossroads_counts crossroads_net crossroads_sumo crossroads_format crossroads_core
       pugixml::pugixml nlohmann_json::nlohmann_json)
