# Cropping a network to the corridor its counted movements span (netconvert keeps the ids).
crossroads_module(crop
  SOURCES crop.cpp
  DEPS crossroads_demand crossroads_movements crossroads_net crossroads_sumo crossroads_core)
