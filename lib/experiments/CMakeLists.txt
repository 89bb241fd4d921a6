crossroads_module(experiments
  SOURCES settings.cpp demand.cpp plan.cpp tables.cpp report.cpp experiments.cpp
  DEPS crossroads_eval crossroads_movements crossroads_counts crossroads_csv crossroads_format crossroads_core nlohmann_json::nlohmann_json)
