# Geographic projection (PROJ): WGS 84 to a network's coordinates and back.
crossroads_module(geom
  SOURCES projection.cpp
  DEPS crossroads_net crossroads_format crossroads_core PROJ::proj)
