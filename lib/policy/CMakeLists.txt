crossroads_module(policy
  SOURCES streams.cpp observation.cpp mechanism.cpp allway.cpp mlp.cpp policies.cpp controller.cpp metrics.cpp
  DEPS crossroads_net crossroads_core Eigen3::Eigen nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
