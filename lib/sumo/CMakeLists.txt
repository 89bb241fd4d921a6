crossroads_module(sumo
  SOURCES tools.cpp config.cpp simulation.cpp
  DEPS crossroads_core pugixml::pugixml libsumo::sumocpp)
