#pragma once
// `--policy torch:FILE.pt` (policy-runner.md): a TorchScript module, observation in, (Q_stop, Q_go)
// out, the larger wins; written by `train` or exported from Python with torch.jit.save.
#include "policy/policies.hpp"
#include "qnet/network.hpp"

namespace crossroads::qnet {

class TorchPolicy : public policy::Policy {
public:
    explicit TorchPolicy(Net net) : m_net(std::move(net)) {}
    std::string name() const override { return "torch"; }
    bool needs_observation() const override { return true; }
    policy::Action decide_one(const policy::PolicyInput&, int, const float* observation) override;

private:
    Net m_net;
};

// Makes TorchPolicy objects from a file name (one load per file and process: a corridor has a
// controller per junction; each gets its own copy).
policy::PolicyMaker torch_policy_maker();
// Makes policy::make_policy understand torch:FILE in this program (and sets one torch thread);
// `eval` gets the same through the plugin (torch_plugin.cpp).
void register_torch_policy();

}  // namespace crossroads::qnet
