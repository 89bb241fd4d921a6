crossroads_module(eval
  SOURCES options.cpp command_line.cpp metrics.cpp control.cpp lights_off.cpp collisions.cpp results.cpp case_run.cpp runner.cpp eval.cpp
  DEPS crossroads_policy crossroads_net crossroads_sumo crossroads_csv crossroads_format crossroads_core nlohmann_json::nlohmann_json libsumo::sumocpp)
