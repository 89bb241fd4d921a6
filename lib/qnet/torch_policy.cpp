#include "qnet/torch_policy.hpp"

#include "policy/observation.hpp"

#include <map>
#include <mutex>

namespace crossroads::qnet {

policy::Action TorchPolicy::decide_one(const policy::PolicyInput&, int, const float* observation) {
    auto q = m_net.q_values(observation);
    return q[1] > q[0] ? policy::Action::go : policy::Action::stop;
}

policy::PolicyMaker torch_policy_maker() {
    return [](const std::string& file) -> std::unique_ptr<policy::Policy> {
        static std::mutex mutex;
        static std::map<std::string, Net> cache;
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(file);
        if (it == cache.end()) it = cache.emplace(file, Net::load(file, policy::kObservationSize)).first;
        return std::make_unique<TorchPolicy>(it->second.clone());
    };
}

void register_torch_policy() {
    use_one_thread();
    policy::register_policy_kind("torch", torch_policy_maker());
}

} // namespace crossroads::qnet
