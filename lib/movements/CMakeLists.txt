crossroads_module(movements
  SOURCES movements.cpp
  DEPS crossroads_sites crossroads_counts crossroads_csv crossroads_net crossroads_format crossroads_core)
