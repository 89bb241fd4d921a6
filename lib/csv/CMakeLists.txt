crossroads_module(csv
  SOURCES reader.cpp
  DEPS crossroads_core fccp::fccp)
