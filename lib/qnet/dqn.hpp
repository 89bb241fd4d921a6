#pragma once
// The learner: DQN with the Rainbow parts that matter here (Hessel et al. 2018): double Q-learning
// (the online network picks a', the target network values it: the paper's equation 1), a dueling
// head (network.hpp), n-step returns and prioritised replay (lib/learn). Autograd, the networks
// and their files are libtorch's; Adam is written with in-place tensor ops because
// torch::optim::Adam::step() measured about 20x slower in this build (torch-notes.md).
#include "learn/nstep.hpp"
#include "qnet/network.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace crossroads::qnet {

struct DqnOptions {
    double learning_rate = 0.0005;  // Table 1
    double adam_beta1 = 0.9;
    double adam_beta2 = 0.999;
    double adam_epsilon = 1.5e-4;  // Rainbow's Adam epsilon
    bool double_q = true;
    double huber_delta =
        1.0;                  // the TD loss is Huber's (squared within delta): a rare large error does not swamp a step
    double grad_clip = 10.0;  // global gradient norm limit
};

class DqnLearner {
public:
    DqnLearner(const NetShape& shape, const DqnOptions& options, uint64_t seed);
    ~DqnLearner();

    // One Adam step on the batch with importance-sampling `weights`; returns the TD errors
    // (target - Q(o, a)) for the replay's priorities.
    std::vector<float> train(const std::vector<const learn::Transition*>& batch, const std::vector<float>& weights);
    // The target network becomes a copy of the online one.
    void sync_target();
    const Net& online() const { return m_online; }
    long updates() const { return m_updates; }

    // The networks and Adam's moments (files in `dir`: online.pt, target.pt, adam.pt).
    void save(const std::filesystem::path& dir) const;
    void load(const std::filesystem::path& dir);

private:
    struct Adam;
    NetShape m_shape;
    DqnOptions m_options;
    Net m_online, m_target;
    std::unique_ptr<Adam> m_adam;
    long m_updates = 0;
};

}  // namespace crossroads::qnet
