crossroads_module(reconstruct
  SOURCES reconstruct.cpp
  DEPS crossroads_calib crossroads_geh crossroads_crop crossroads_demand crossroads_mapbuild crossroads_movements crossroads_sites crossroads_signals crossroads_counts crossroads_net crossroads_sumo
       crossroads_format crossroads_core nlohmann_json::nlohmann_json)
