crossroads_module(movements
  SOURCES movements.cpp
  DEPS crossroads_counts crossroads_csv crossroads_net crossroads_report crossroads_core)
