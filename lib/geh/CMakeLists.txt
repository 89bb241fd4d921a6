# geh-report: a scenario loaded once, simulated over seeds, each counted movement compared with
# its counts (GEH and the other statistics), the diagnosis of what failed, and the report.
crossroads_module(geh
  SOURCES geh.cpp counter.cpp simulate.cpp report.cpp diagnosis.cpp diagnosis_output.cpp probe.cpp corridor_map.cpp scenario.cpp
  DEPS crossroads_demand crossroads_movements crossroads_counts crossroads_net crossroads_sumo crossroads_format crossroads_core
       pugixml::pugixml nlohmann_json::nlohmann_json libsumo::sumocpp)
