# UTDF timing reading, SUMO program writing and stop-bar lanes. Only the movement types come from
# lib/movements (the classifier is passed in), so the module builds before the mapping library
# exists; netconvert (lib/sumo) applies the lanes.
crossroads_module(signals
  SOURCES utdf.cpp programs.cpp greens.cpp lanes.cpp resplit.cpp counted.cpp lights.cpp warrant.cpp right_of_way.cpp
  DEPS crossroads_movements crossroads_net crossroads_sumo crossroads_csv crossroads_format crossroads_core)
