#include "policy/mechanism.hpp"

#include <algorithm>
#include <limits>

namespace crossroads::policy {

double priority_score(const StreamStats& stats, int stream) {
    return 0.5 * (stats.waiting[size_t(stream)] + stats.queue[size_t(stream)]);
}

bool about_to_enter(const ZoneVehicle& v, double dt) {
    double next = std::max(0.0, v.speed) + kGoAcceleration * dt;
    return v.distance <= next * dt + next * next / (2 * kEntryDecel) + kEntryMargin;
}

bool committed(const ZoneVehicle& v) {
    return v.speed > 0.5 && v.distance < v.speed * v.speed / (2 * kEntryDecel) + kCommitMargin;
}

void Mechanism::resolve(const ControlledJunction& junction, const JunctionSnapshot& snapshot, const StreamStats& stats,
                        const std::vector<uint8_t>& controlled, std::vector<Action>& actions, DecisionCounts& counts) {
    const auto& zone = snapshot.zone;
    m_lane_front.assign(junction.lanes().size(), std::numeric_limits<double>::infinity());
    for (const auto& v : zone)
        if (v.lane >= 0 && size_t(v.lane) < m_lane_front.size())
            m_lane_front[size_t(v.lane)] = std::min(m_lane_front[size_t(v.lane)], v.distance);
    auto entrant = [&](size_t i) {
        const auto& v = zone[i];
        return controlled[i] && actions[i] == Action::go && v.lane >= 0 && size_t(v.lane) < m_lane_front.size() &&
               v.distance <= m_lane_front[size_t(v.lane)] && about_to_enter(v);
    };

    // RVs that can no longer stop at the line enter whatever is decided: they keep their Go and
    // count as inside for everyone else (a Stop would only make SUMO brake them into the box).
    std::array<bool, kStreams> occupied = snapshot.inside;
    std::array<uint16_t, kStreams> cleared = snapshot.cleared;
    std::array<bool, kStreams> entering{};
    for (size_t i = 0; i < zone.size(); ++i)
        if (entrant(i) && committed(zone[i])) {
            size_t s = size_t(zone[i].stream);
            occupied[s] = entering[s] = true;
            cleared[s] = 0;
        }

    // Step 1: nobody enters across a conflicting stream that is occupied inside the junction.
    std::array<bool, kStreams> wants{};
    std::array<long, kStreams> best_rank;
    best_rank.fill(std::numeric_limits<long>::max());
    for (size_t i = 0; i < zone.size(); ++i) {
        if (!entrant(i) || committed(zone[i])) continue;
        int s = zone[i].stream;
        bool blocked = false;
        for (int k = 0; k < kStreams && !blocked; ++k)
            if (occupied[size_t(k)] && junction.conflicts(s, k) && !(cleared[size_t(k)] >> s & 1u)) blocked = true;
        if (blocked) {
            actions[i] = Action::stop;
            ++counts.conflict_decisions;
            continue;
        }
        wants[size_t(s)] = true;
        best_rank[size_t(s)] = std::min(best_rank[size_t(s)], zone[i].id_rank);
    }

    // Step 2: streams in priority order; a stream enters unless it conflicts with one admitted.
    std::array<int, kStreams> order{};
    int n = 0;
    for (int s = 0; s < kStreams; ++s)
        if (wants[size_t(s)]) order[size_t(n++)] = s;
    std::sort(order.begin(), order.begin() + n, [&](int a, int b) {
        double pa = priority_score(stats, a), pb = priority_score(stats, b);
        if (pa != pb) return pa > pb;
        return best_rank[size_t(a)] < best_rank[size_t(b)];
    });
    std::array<bool, kStreams> admitted = entering;
    for (int k = 0; k < n; ++k) {
        int s = order[size_t(k)];
        bool ok = true;
        for (int t = 0; t < kStreams && ok; ++t)
            if (admitted[size_t(t)] && junction.conflicts(s, t)) ok = false;
        admitted[size_t(s)] = ok;
    }
    for (size_t i = 0; i < zone.size(); ++i) {
        if (!entrant(i) || committed(zone[i])) continue;
        if (!admitted[size_t(zone[i].stream)]) {
            actions[i] = Action::stop;
            ++counts.conflict_decisions;
        }
    }
}

}  // namespace crossroads::policy
