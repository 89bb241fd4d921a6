crossroads_module(report
  SOURCES csv.cpp svg.cpp
  DEPS crossroads_core nlohmann_json::nlohmann_json)
