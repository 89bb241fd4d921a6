#include "policy/allway.hpp"

#include <algorithm>
#include <map>

namespace crossroads::policy {

void allway_hold(const ControlledJunction& junction, const JunctionSnapshot& snap, const std::vector<uint8_t>& stopped,
                 const std::vector<uint8_t>& commanded, const std::vector<Action>& actions,
                 std::vector<uint8_t>& hold) {
    hold.assign(snap.zone.size(), 0);
    std::array<bool, kStreams> busy = snap.inside;  // streams inside, entering or admitted
    // The leader of each lane: only it can be at the line.
    std::map<int, size_t> leader;
    for (size_t i = 0; i < snap.zone.size(); ++i) {
        auto [it, fresh] = leader.emplace(snap.zone[i].lane, i);
        if (!fresh && snap.zone[i].distance < snap.zone[it->second].distance) it->second = i;
    }
    std::vector<size_t> waiting;
    for (const auto& [lane, i] : leader) {
        const ZoneVehicle& v = snap.zone[i];
        const bool policy_go = i < commanded.size() && commanded[i] && actions[i] == Action::go;
        const bool policy_stop = i < commanded.size() && commanded[i] && !policy_go;
        if (policy_stop) continue;
        if (!policy_go && !stopped[i] && v.speed < kAllwayStartSpeed + 1.0 + v.distance) {
            hold[i] = 1;  // has not halted at the line yet: brake for it (SUMO's 's' alone lets some roll on)
            continue;
        }
        if (v.distance > kAllwayLineReach) continue;
        // Faster than a start from the line: admitted before, on its way in. Slower: halted or
        // just starting after its stop (SUMO can stop it and start it again within one step).
        if (policy_go || v.speed >= kAllwayStartSpeed)
            busy[static_cast<size_t>(v.stream)] = true;
        else
            waiting.push_back(i);
    }
    std::sort(waiting.begin(), waiting.end(), [&](size_t a, size_t b) {
        const ZoneVehicle &x = snap.zone[a], &y = snap.zone[b];
        return x.waiting != y.waiting ? x.waiting > y.waiting : x.id_rank < y.id_rank;
    });
    for (size_t i : waiting) {
        const int s = snap.zone[i].stream;
        bool blocked = false;
        for (int k = 0; k < kStreams && !blocked; ++k)
            blocked = busy[static_cast<size_t>(k)] && junction.conflicts(s, k);
        if (blocked)
            hold[i] = 1;
        else
            busy[static_cast<size_t>(s)] = true;
    }
}

}  // namespace crossroads::policy
