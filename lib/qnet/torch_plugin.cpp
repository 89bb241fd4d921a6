// The plugin `eval` loads for --policy torch:FILE (policy/policies.cpp load_plugin): the maker of
// TorchPolicy, handed over as a policy::PolicyMaker so that the registry stays the program's own.
#include "qnet/torch_policy.hpp"

extern "C" __attribute__((visibility("default"))) void* crossroads_torch_policy_maker() {
    crossroads::qnet::use_one_thread();
    return new crossroads::policy::PolicyMaker(crossroads::qnet::torch_policy_maker());
}
