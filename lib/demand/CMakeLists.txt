crossroads_module(demand
  SOURCES graph.cpp site_index.cpp corridor.cpp candidates.cpp fit.cpp vehicles.cpp demand.cpp
  DEPS crossroads_movements crossroads_counts crossroads_net crossroads_sumo crossroads_core Eigen3::Eigen pugixml::pugixml nlohmann_json::nlohmann_json)
