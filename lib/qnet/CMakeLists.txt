# The learner's networks on libtorch (optional: without find_package(Torch) neither this library
# nor `train` is built (find_package in the top CMakeLists.txt), and torch: policies say so). <torch/torch.h> is compiled only here.
if(Torch_FOUND)
  crossroads_module(qnet
    SOURCES network.cpp dqn.cpp torch_policy.cpp train.cpp workers.cpp report.cpp
    DEPS crossroads_learn crossroads_eval crossroads_policy crossroads_format crossroads_core nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
  target_compile_definitions(crossroads_qnet PUBLIC CROSSROADS_HAVE_TORCH=1)
  # `eval --policy torch:FILE` loads this beside the eval program (policy/plugin.cpp), so that
  # eval itself neither links nor loads libtorch.
  add_library(crossroads_torch_policy MODULE torch_plugin.cpp)
  target_link_libraries(crossroads_torch_policy PRIVATE crossroads_qnet)
  set_target_properties(crossroads_torch_policy PROPERTIES PREFIX "" OUTPUT_NAME crossroads-torch-policy
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  message(STATUS "libtorch found: building lib/qnet and train")
else()
  message(STATUS "libtorch not found: train is not built, torch: policies are refused")
endif()
