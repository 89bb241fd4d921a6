crossroads_module(sumo
  SOURCES tools.cpp config.cpp simulation.cpp xml.cpp
  DEPS crossroads_core pugixml::pugixml libsumo::sumocpp)
