if(TARGET crossroads_qnet)
  crossroads_unit_test(qnet SOURCES test_dqn.cpp test_network.cpp LIBS crossroads_qnet crossroads_test_support)
endif()
