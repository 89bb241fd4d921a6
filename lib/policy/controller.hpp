#pragma once
// What the runner calls every step for one controlled junction: the policy decides for every
// controlled RV in the zone, then the conflict-resolution mechanism (paper 3.3) post-processes.
// No simulator here: the runner fills the JunctionSnapshot and applies the returned actions.
#include "policy/observation.hpp"
#include "policy/snapshot.hpp"
#include "policy/streams.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::policy {

enum class ObservationSource { truth, v2v };
enum class V2VMode { long_range, short_range };

struct ControlOptions {
    double zone = 30;       // control zone length before the stop line, m
    bool mechanism = true;  // --mechanism on|off
    ObservationSource obs = ObservationSource::truth;
    V2VMode v2v = V2VMode::long_range;
    double per = 0;     // packet error rate per hop, [0, 1]
    uint64_t seed = 1;  // V2V delivery draws
};

// Counts for the conflict rate (paper 3.3 step 3): decisions of controlled RVs and how many Go
// decisions the mechanism turned into Stop.
struct DecisionCounts {
    long decisions = 0;
    long go = 0;
    long conflict_decisions = 0;
    double conflict_rate() const { return decisions > 0 ? double(conflict_decisions) / decisions : 0.0; }
};

class Policy;  // policy/policies.hpp

class JunctionController {
public:
    // `policy_spec` is "go", "queue" or "mlp:FILE" (throws UsageError for an unknown name and
    // InputError for a bad weights file). One controller per controlled junction: the queue
    // policy keeps per-junction state.
    JunctionController(ControlledJunction junction, const std::string& policy_spec, const ControlOptions& options);
    // The same with a policy object (a learner's exploring policy in a training rollout).
    JunctionController(ControlledJunction junction, std::unique_ptr<Policy> policy, const ControlOptions& options);
    ~JunctionController();
    JunctionController(JunctionController&&) noexcept;
    JunctionController& operator=(JunctionController&&) noexcept;

    // Decides for the snapshot. actions is resized to snapshot.zone.size(); entry i is the action
    // for zone[i]. controlled[i] tells whether zone[i] is a controlled RV (an RV on a controlled
    // stream); the runner leaves the others to SUMO. No allocation once the vectors have grown.
    // Applying a Go (done by the runner, eval/control.hpp kGoSpeedMode): the mechanism, not SUMO's
    // right-of-way, decides who enters, so a Go RV must
    // not also yield by SUMO's priority rules (speed mode 23: safe speed and accel/decel limits
    // kept, right of way off; back to 31 on Stop; keep 23 while it crosses, so that a left-turner
    // inside does not wait at SUMO's internal stop for traffic the mechanism holds). With both, an
    // RV the mechanism admitted from a minor road waits for major-road RVs the mechanism is
    // holding: on tests/eval/packs/cross at 100% RVs (600 steps after 100 warm-up) `go` averaged
    // 45.0 s of waiting with speed mode 31 everywhere and 0.51 s with 23 on Go (notl: 4.07 s).
    void step(const JunctionSnapshot& snapshot, std::vector<Action>& actions, std::vector<uint8_t>& controlled);

    const ControlledJunction& junction() const { return m_junction; }
    const DecisionCounts& counts() const { return m_counts; }
    // With --obs v2v: the V2V estimate of every controlled RV against the truth in the last
    // step (empty otherwise), for series.csv (paper Figure 21). Every policy pays for it, not
    // only those that read the observation, so that the error does not depend on the policy.
    const EstimationError& estimation_error() const { return m_error; }

private:
    struct Impl;
    ControlledJunction m_junction;
    ControlOptions m_options;
    DecisionCounts m_counts;
    EstimationError m_error;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace crossroads::policy
