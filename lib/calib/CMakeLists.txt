crossroads_module(calib
  SOURCES geh.cpp counter.cpp simulate.cpp report.cpp calibrate.cpp crop.cpp drivers.cpp diagnosis.cpp diagnosis_output.cpp probe.cpp corridor_map.cpp scenario.cpp
  DEPS crossroads_demand crossroads_movements crossroads_counts crossroads_net crossroads_sumo crossroads_report crossroads_core
       pugixml::pugixml nlohmann_json::nlohmann_json libsumo::sumocpp)
