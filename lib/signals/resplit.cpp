#include "signals/resplit.hpp"

#include "format/csv.hpp"

#include <algorithm>
#include <cmath>

namespace crossroads::signals {

namespace {

int lanes_of(const Intersection& in, const std::string& column) {
    auto it = in.lane_counts.find(column);
    return it == in.lane_counts.end() ? -1 : it->second.lanes;  // -1: the file does not say
}

// Whether the approach's left runs in permitted phases only.
bool left_permitted_only(const Intersection& in, const std::string& approach) {
    const LaneGroup* left = in.find_group(approach, 'L');
    return left && left->protected_phases.empty() && !left->permitted_phases.empty();
}

// Counted flow of each lane group the timing has, in through vehicles (a permitted left weighs
// as left_turn_equivalent of them where ResplitOptions asks), with shared turns folded into
// their through.
std::map<std::string, double> group_flows(const Intersection& in, const GroupVolumes& volumes,
                                          const ResplitOptions& options) {
    std::map<std::string, double> flow;
    for (const char* approach : {"NB", "EB", "SB", "WB", "NE", "NW", "SE", "SW"}) {
        std::string a = approach;
        auto volume = [&](char turn) { return volume_of(volumes, a + turn); };
        double left = volume('L') + volume('U'), through = volume('T'), right = volume('R');
        if (options.opposing_green_share > 0 && left_permitted_only(in, a))
            left *= left_turn_equivalent(opposing_flow(volumes, a) / options.opposing_green_share,
                                         options.saturation_per_lane, options.left_critical_headway,
                                         options.left_follow_up_headway);
        bool has_through = lanes_of(in, a + "T") > 0;
        if (has_through && lanes_of(in, a + "L") == 0) through += left, left = 0;
        if (has_through && lanes_of(in, a + "R") == 0) through += right, right = 0;
        flow[a + "L"] = left;
        flow[a + "T"] = through;
        flow[a + "R"] = right;
    }
    return flow;
}

// A phase's flow ratio: the largest of the lane groups it serves, protected or permitted (a
// permitted left still needs the phase's green, and more of it while it yields).
std::map<int, double> phase_ratios(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options) {
    auto flows = group_flows(in, volumes, options);
    std::map<int, double> ratio;
    for (const auto& g : in.lane_groups) {
        int lanes = std::max(1, lanes_of(in, g.name()));
        double y = flows[g.name()] / (lanes * options.saturation_per_lane);
        for (const auto* phases : {&g.protected_phases, &g.permitted_phases})
            for (int p : *phases) ratio[p] = std::max(ratio[p], y);
    }
    return ratio;
}

// The phases that run (a BRP and some green), by barrier and ring, with each ring's minimum
// (MinGreen + Yellow + AllRed of its phases), summed flow ratio and clearances.
struct Ring {
    std::vector<int> phases;
    double minimum = 0;
    double ratio = 0;
    double clearance = 0;
};
using Rings = std::map<int, std::map<int, Ring>>;  // barrier -> ring number -> ring

Rings rings_of(const Intersection& in, std::map<int, double>& ratio) {
    Rings rings;
    for (const auto& [n, t] : in.phases) {
        if (t.max_green <= 0) continue;
        Ring& ring = rings[t.barrier][t.ring];
        ring.phases.push_back(n);
        ring.minimum += t.min_green + t.yellow + t.all_red;
        ring.ratio += ratio[n];
        ring.clearance += t.yellow + t.all_red;
    }
    return rings;
}

// A barrier's shortest length: its ring whose minimum greens and clearances add up to most.
double barrier_minimum(const std::map<int, Ring>& by_ring) {
    double minimum = 0;
    for (const auto& [r, ring] : by_ring) minimum = std::max(minimum, ring.minimum);
    return minimum;
}

// The ring of a barrier whose ratios add up to more (on a tie, the one with more clearance).
const Ring& critical_ring(const std::map<int, Ring>& by_ring) {
    const Ring* critical = nullptr;
    for (const auto& [r, ring] : by_ring)
        if (!critical || ring.ratio > critical->ratio ||
            (ring.ratio == critical->ratio && ring.clearance > critical->clearance))
            critical = &ring;
    return *critical;
}

// `total` shared among items in proportion to their ratios, none below its floor: Webster's
// split, g = (C - L) y / Y, which gives every critical phase the same degree of saturation,
// with the minimum greens as bounds. An item held at its floor drops out and the others share
// the rest at the same rate. Items without flow keep their floor; when none has flow the rest
// is shared equally. Needs total >= the sum of the floors.
std::vector<double> share_by_ratio(double total, const std::vector<double>& ratio, const std::vector<double>& floor) {
    const std::size_t n = ratio.size();
    std::vector<bool> at_floor(n, false);
    double flowing = 0;
    for (std::size_t i = 0; i < n; ++i) flowing += ratio[i];
    std::vector<double> share(floor);
    if (flowing <= 0) {
        double floors = 0;
        for (double f : floor) floors += f;
        for (double& s : share) s += (total - floors) / static_cast<double>(n);
        return share;
    }
    for (std::size_t i = 0; i < n; ++i) at_floor[i] = ratio[i] <= 0;
    for (bool changed = true; changed;) {
        changed = false;
        double rest = total, rate_sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (at_floor[i])
                rest -= floor[i];
            else
                rate_sum += ratio[i];
        }
        if (rate_sum <= 0) break;
        double rate = rest / rate_sum;  // seconds of green per unit of flow ratio
        for (std::size_t i = 0; i < n; ++i) {
            if (at_floor[i]) continue;
            share[i] = ratio[i] * rate;
            if (share[i] < floor[i]) at_floor[i] = true, changed = true;
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (at_floor[i]) share[i] = floor[i];
    return share;
}

}  // namespace

double volume_of(const GroupVolumes& volumes, const std::string& column) {
    auto it = volumes.find(column);
    return it == volumes.end() ? 0.0 : it->second;
}

double left_turn_equivalent(double opposing_flow, double saturation_per_lane, double critical_headway,
                            double follow_up_headway) {
    if (opposing_flow <= 0) return 1.0;
    double permitted = opposing_flow * std::exp(-opposing_flow * critical_headway / 3600) /
                       (1 - std::exp(-opposing_flow * follow_up_headway / 3600));
    return std::max(1.0, saturation_per_lane / permitted);
}

double opposing_flow(const GroupVolumes& volumes, const std::string& bound) {
    static const std::map<std::string, std::string> facing{{"EB", "WB"}, {"WB", "EB"}, {"NB", "SB"}, {"SB", "NB"},
                                                           {"NE", "SW"}, {"SW", "NE"}, {"NW", "SE"}, {"SE", "NW"}};
    auto it = facing.find(bound);
    if (it == facing.end()) return 0.0;
    return volume_of(volumes, it->second + "T") + volume_of(volumes, it->second + "R");
}

CriticalPath critical_path(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options) {
    auto ratio = phase_ratios(in, volumes, options);
    CriticalPath path;
    for (const auto& [b, by_ring] : rings_of(in, ratio)) {
        const Ring& critical = critical_ring(by_ring);
        path.flow_ratio += critical.ratio;
        path.lost_time += critical.clearance;
        path.phases.insert(path.phases.end(), critical.phases.begin(), critical.phases.end());
    }
    return path;
}

double minimum_cycle(const Intersection& in) {
    std::map<int, double> no_ratios;
    double cycle = 0;
    for (const auto& [b, by_ring] : rings_of(in, no_ratios)) {
        cycle += barrier_minimum(by_ring);
    }
    return cycle;
}

Intersection resplit(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options,
                     std::vector<std::string>& notes) {
    const std::string where = "INTID " + in.id + ": ";
    auto ratio = phase_ratios(in, volumes, options);
    Rings rings = rings_of(in, ratio);
    // Per barrier, in order: its critical ring's ratio and clearance, and its green's floor (the
    // larger ring minimum less that clearance).
    std::vector<double> barrier_ratios, barrier_floors, barrier_clearances;
    double total_ratio = 0, minimum_cycle = 0;
    for (const auto& [b, by_ring] : rings) {
        double minimum = barrier_minimum(by_ring);
        const Ring& critical = critical_ring(by_ring);
        barrier_ratios.push_back(critical.ratio);
        barrier_clearances.push_back(critical.clearance);
        barrier_floors.push_back(minimum - critical.clearance);
        minimum_cycle += minimum;
        total_ratio += critical.ratio;
    }
    double spare = in.plan.cycle - minimum_cycle;
    if (total_ratio <= 0 || spare <= 0) {
        notes.push_back(where +
                        (total_ratio <= 0 ? "no counted flow on its phases" : "its minimum greens fill the cycle") +
                        "; the plan's splits are kept");
        return in;
    }
    // The barriers' green (the cycle less their critical rings' clearances) by their critical
    // rings' ratios, then each ring's green by its phases' ratios.
    double barrier_green = in.plan.cycle;
    for (double c : barrier_clearances) barrier_green -= c;
    std::vector<double> barrier_greens = share_by_ratio(barrier_green, barrier_ratios, barrier_floors);
    Intersection out = in;
    std::string changes;
    std::size_t barrier_index = 0;
    for (const auto& [b, by_ring] : rings) {
        double barrier = barrier_greens[barrier_index] + barrier_clearances[barrier_index];
        ++barrier_index;
        for (const auto& [r, ring] : by_ring) {
            std::vector<double> ratios, floors;
            for (int p : ring.phases) ratios.push_back(ratio[p]), floors.push_back(in.phases.at(p).min_green);
            std::vector<double> greens = share_by_ratio(barrier - ring.clearance, ratios, floors);
            for (std::size_t i = 0; i < ring.phases.size(); ++i) {
                int p = ring.phases[i];
                out.phases.at(p).max_green = greens[i];
                changes += (changes.empty() ? "" : ", ") + std::string("D") + std::to_string(p) + " " +
                           format::csv_number(in.phases.at(p).max_green, 1) + " -> " +
                           format::csv_number(greens[i], 1) + " s";
            }
        }
    }
    notes.push_back(where + "splits re-timed for the counted flows (MaxGreen " + changes + ")");
    return out;
}

}  // namespace crossroads::signals
