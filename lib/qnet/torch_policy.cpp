#include "qnet/torch_policy.hpp"

#include "policy/mlp.hpp"
#include "policy/observation.hpp"

#include <map>
#include <mutex>
#include <optional>

namespace crossroads::qnet {

policy::Action TorchPolicy::decide_one(const policy::PolicyInput&, int, const float* observation) {
    auto q = m_net.q_values(observation);
    return q[1] > q[0] ? policy::Action::go : policy::Action::stop;
}

policy::PolicyMaker torch_policy_maker() {
    return [](const std::string& file) -> std::unique_ptr<policy::Policy> {
        struct Loaded {
            Net net;
            std::optional<policy::MlpNetwork> mlp;  // the same function on Eigen, where it folds
        };
        static std::mutex mutex;
        static std::map<std::string, Loaded> cache;
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(file);
        if (it == cache.end()) {
            Net net = Net::load(file, policy::kObservationSize);
            auto mlp = net.to_mlp();
            it = cache.emplace(file, Loaded{std::move(net), std::move(mlp)}).first;
        }
        if (it->second.mlp) return std::make_unique<policy::MlpPolicy>(*it->second.mlp);
        return std::make_unique<TorchPolicy>(it->second.net.clone());
    };
}

void register_torch_policy() {
    use_one_thread();
    policy::register_policy_kind("torch", torch_policy_maker());
}

}  // namespace crossroads::qnet
