crossroads_module(sites
  SOURCES sites.cpp
  DEPS crossroads_geom crossroads_counts crossroads_csv crossroads_net crossroads_format crossroads_core)
