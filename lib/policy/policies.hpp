#pragma once
// The RV policies (policy-runner.md): go, queue and mlp:FILE. A policy decides Stop or Go for
// every controlled RV of one junction; the mechanism post-processes afterwards.
#include "policy/mlp.hpp"
#include "policy/observation.hpp"
#include "policy/snapshot.hpp"
#include "policy/streams.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::policy {

struct PolicyInput {
    const ControlledJunction& junction;
    const JunctionSnapshot& snapshot;
    const std::vector<uint8_t>& controlled;  // per zone entry
    const StreamStats& truth;                // normalized truth stats
};

class Policy {
public:
    virtual ~Policy() = default;
    virtual std::string name() const = 0;
    // Whether decide_one needs the 97-value observation of each RV (only mlp does; the runner
    // skips building observations otherwise).
    virtual bool needs_observation() const { return false; }
    // Called once per step before the per-RV decisions (queue updates its phase here).
    virtual void begin_step(const PolicyInput&) {}
    // The decision for the controlled RV zone[index]; `observation` is its 97 values, or null
    // when needs_observation() is false.
    virtual Action decide_one(const PolicyInput& input, int index, const float* observation) = 0;
};

// Every controlled RV decides Go; the mechanism alone coordinates.
class GoPolicy : public Policy {
public:
    std::string name() const override { return "go"; }
    Action decide_one(const PolicyInput&, int, const float*) override { return Action::go; }
};

// An RV "virtual signal": the compatible pair of streams (two controlled streams that do not
// conflict; a stream alone where it has no compatible partner) with the largest waiting time x
// queue product gets Go for 15 s, with 3 s of all-Stop clearance between changes. The product
// of a stream is the summed waiting time of all its vehicles in the zone (mean waiting x queue);
// ties go to the longer queue, then to the current pair, then to the first pair. When the green
// ends and the same pair is still the best, it keeps Go without clearance.
class QueuePolicy : public Policy {
public:
    static constexpr double kGreen = 15.0;
    static constexpr double kClearance = 3.0;
    std::string name() const override { return "queue"; }
    void begin_step(const PolicyInput& input) override;
    Action decide_one(const PolicyInput& input, int index, const float*) override;
    // The current pair (stream indices, -1 for none; second -1 for a single stream) and phase.
    std::pair<int, int> active() const { return m_active; }
    bool in_clearance(double time) const { return time < m_clearance_until; }

private:
    std::vector<std::pair<int, int>> m_pairs;
    bool m_pairs_built = false;
    std::pair<int, int> m_active{-1, -1};
    double m_green_until = -1e300;
    double m_clearance_until = -1e300;
    bool m_clearing = false;
    std::array<bool, kStreams> m_go{};
};

// The learned Q-network: Go when Q_go > Q_stop, otherwise Stop.
class MlpPolicy : public Policy {
public:
    explicit MlpPolicy(MlpNetwork network) : m_network(std::move(network)) {}
    std::string name() const override { return "mlp"; }
    bool needs_observation() const override { return true; }
    Action decide_one(const PolicyInput&, int, const float* observation) override;

private:
    MlpNetwork m_network;
};

// "go", "queue", "mlp:FILE" or a registered "KIND:FILE". UsageError for another name,
// InputError for a bad FILE.
std::unique_ptr<Policy> make_policy(const std::string& spec);

// Policies whose code lives in a library `policy` cannot depend on: `torch:FILE` (a TorchScript
// Q-network, lib/qnet) is registered by the programs built with libtorch; without it make_policy
// says that this build has none.
using PolicyMaker = std::function<std::unique_ptr<Policy>(const std::string& file)>;
void register_policy_kind(const std::string& kind, PolicyMaker maker);

}  // namespace crossroads::policy
