crossroads_module(learn
  SOURCES reward.cpp nstep.cpp replay.cpp rollout.cpp
  DEPS crossroads_eval crossroads_policy crossroads_core nlohmann_json::nlohmann_json)
