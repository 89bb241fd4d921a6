#include "learn/reward.hpp"

#include <algorithm>

namespace crossroads::learn {

double stream_waiting(const policy::JunctionSnapshot& snapshot, int stream) {
    double sum = 0;
    int n = 0;
    for (const auto& v : snapshot.zone)
        if (v.stream == stream) {
            sum += v.waiting;
            ++n;
        }
    return n > 0 ? sum / n : 0.0;
}

double zone_waiting(const policy::JunctionSnapshot& snapshot) {
    double sum = 0;
    for (const auto& v : snapshot.zone) sum += v.waiting;
    return snapshot.zone.empty() ? 0.0 : sum / double(snapshot.zone.size());
}

double reward(policy::Action chosen, double waiting_next, bool conflict, const RewardOptions& o,
              double zone_waiting_next) {
    double w = std::clamp(waiting_next / o.w_max, 0.0, 1.0);
    double local = chosen == policy::Action::stop ? -w : w;
    double global = std::clamp(zone_waiting_next / o.w_max, 0.0, 1.0);
    return o.lambda_local * local + (conflict ? o.conflict_punishment : 0.0) - o.lambda_global * global;
}

}  // namespace crossroads::learn
