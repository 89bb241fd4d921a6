#include "policy/controller.hpp"

#include "policy/mechanism.hpp"
#include "policy/observation.hpp"
#include "policy/policies.hpp"

namespace crossroads::policy {

struct JunctionController::Impl {
    std::unique_ptr<Policy> policy;
    Mechanism mechanism;
    V2VEstimator v2v;
    StreamStats truth;
    StreamStats estimate;
    StreamStats ground_truth;  // what the V2V estimate is held against (EstimationError)
    std::array<int, kStreams> leads{};
    std::array<float, kObservationSize> observation{};
    Impl(std::unique_ptr<Policy> p, const ControlOptions& o)
        : policy(std::move(p)), v2v(o.v2v == V2VMode::short_range, o.per, o.seed) {}
};

JunctionController::JunctionController(ControlledJunction junction, const std::string& policy_spec,
                                       const ControlOptions& options)
    : m_junction(std::move(junction)),
      m_options(options),
      m_impl(std::make_unique<Impl>(make_policy(policy_spec), options)) {}

JunctionController::JunctionController(ControlledJunction junction, std::unique_ptr<Policy> policy,
                                       const ControlOptions& options)
    : m_junction(std::move(junction)), m_options(options), m_impl(std::make_unique<Impl>(std::move(policy), options)) {}

JunctionController::~JunctionController() = default;
JunctionController::JunctionController(JunctionController&&) noexcept = default;
JunctionController& JunctionController::operator=(JunctionController&&) noexcept = default;

void JunctionController::step(const JunctionSnapshot& snapshot, std::vector<Action>& actions,
                              std::vector<uint8_t>& controlled) {
    const size_t n = snapshot.zone.size();
    actions.assign(n, Action::go);
    controlled.assign(n, 0);
    bool any = false;
    for (size_t i = 0; i < n; ++i) {
        const auto& v = snapshot.zone[i];
        controlled[i] = v.is_rv && m_junction.controlled(v.stream) && v.distance <= m_options.zone;
        any = any || controlled[i];
    }
    Impl& impl = *m_impl;
    truth_stats(snapshot, m_options.zone, impl.truth);
    PolicyInput input{m_junction, snapshot, controlled, impl.truth};
    impl.policy->begin_step(input);
    m_error = {};
    if (!any) return;
    const bool v2v = m_options.obs == ObservationSource::v2v;
    const bool observe = impl.policy->needs_observation();
    if (v2v) {
        V2VEstimator::find_leads(snapshot, impl.leads);
        impl.ground_truth = impl.truth;
        standing_queue(snapshot, m_options.zone, impl.ground_truth.queue);
    }
    for (size_t i = 0; i < n; ++i) {
        if (!controlled[i]) continue;
        if (v2v) {
            impl.v2v.estimate(m_junction, snapshot, impl.leads, int(i), m_options.zone, impl.estimate);
            m_error.add(impl.ground_truth, impl.estimate);
        }
        const float* obs = nullptr;
        if (observe) {
            const StreamStats* stats = v2v ? &impl.estimate : &impl.truth;
            const auto& v = snapshot.zone[i];
            build_observation(snapshot, *stats, stream_leg(v.stream), v.distance, m_options.zone,
                              impl.observation.data());
            obs = impl.observation.data();
        }
        actions[i] = impl.policy->decide_one(input, int(i), obs);
        ++m_counts.decisions;
        if (actions[i] == Action::go) ++m_counts.go;
    }
    if (m_options.mechanism) impl.mechanism.resolve(m_junction, snapshot, impl.truth, controlled, actions, m_counts);
}

}  // namespace crossroads::policy
