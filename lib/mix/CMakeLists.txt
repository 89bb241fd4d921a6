crossroads_module(mix
  SOURCES vtypes.cpp shares.cpp routes.cpp mix.cpp
  DEPS crossroads_demand crossroads_sumo crossroads_counts crossroads_core pugixml::pugixml nlohmann_json::nlohmann_json)
