crossroads_unit_test(signals
  SOURCES test_utdf.cpp test_programs.cpp test_greens.cpp test_lanes.cpp test_resplit.cpp test_counted.cpp test_chattanooga.cpp test_reconstruct_signals.cpp test_warrant.cpp test_right_of_way.cpp
  LIBS crossroads_signals crossroads_reconstruct crossroads_movements crossroads_sites crossroads_mapbuild
       crossroads_test_support)
