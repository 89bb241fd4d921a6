# Writers shared by every command: CSV numbers and rows, SVG plots and maps, HTML pages (reading CSV is lib/csv).
crossroads_module(format
  SOURCES csv.cpp svg.cpp
  DEPS crossroads_core nlohmann_json::nlohmann_json)
