#include "signals/resplit.hpp"

#include "report/csv.hpp"

#include <algorithm>

namespace crossroads::signals {

namespace {

int lanes_of(const Intersection& in, const std::string& column) {
    auto it = in.lane_counts.find(column);
    return it == in.lane_counts.end() ? -1 : it->second.lanes;  // -1: the file does not say
}

// Counted flow of each lane group the timing has, with shared turns folded into their through.
std::map<std::string, double> group_flows(const Intersection& in, const GroupVolumes& volumes) {
    std::map<std::string, double> flow;
    for (const char* approach : {"NB", "EB", "SB", "WB", "NE", "NW", "SE", "SW"}) {
        std::string a = approach;
        auto volume = [&](char turn) {
            auto it = volumes.find(a + turn);
            return it == volumes.end() ? 0.0 : it->second;
        };
        double left = volume('L') + volume('U'), through = volume('T'), right = volume('R');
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
    auto flows = group_flows(in, volumes);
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

}  // namespace

CriticalPath critical_path(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options) {
    auto ratio = phase_ratios(in, volumes, options);
    CriticalPath path;
    for (const auto& [b, by_ring] : rings_of(in, ratio)) {
        const Ring* critical = nullptr;
        for (const auto& [r, ring] : by_ring)
            if (!critical || ring.ratio > critical->ratio ||
                (ring.ratio == critical->ratio && ring.clearance > critical->clearance))
                critical = &ring;
        path.flow_ratio += critical->ratio;
        path.lost_time += critical->clearance;
        path.phases.insert(path.phases.end(), critical->phases.begin(), critical->phases.end());
    }
    return path;
}

Intersection resplit(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options,
                     std::vector<std::string>& notes) {
    const std::string where = "INTID " + in.id + ": ";
    auto ratio = phase_ratios(in, volumes, options);
    Rings rings = rings_of(in, ratio);
    double total_ratio = 0, minimum_cycle = 0;
    std::map<int, double> barrier_min, barrier_ratio;
    for (const auto& [b, by_ring] : rings) {
        for (const auto& [r, ring] : by_ring) {
            barrier_min[b] = std::max(barrier_min[b], ring.minimum);
            barrier_ratio[b] = std::max(barrier_ratio[b], ring.ratio);
        }
        minimum_cycle += barrier_min[b];
        total_ratio += barrier_ratio[b];
    }
    double spare = in.plan.cycle - minimum_cycle;
    if (total_ratio <= 0 || spare <= 0) {
        notes.push_back(where +
                        (total_ratio <= 0 ? "no counted flow on its phases" : "its minimum greens fill the cycle") +
                        "; the plan's splits are kept");
        return in;
    }
    Intersection out = in;
    std::string changes;
    for (const auto& [b, by_ring] : rings) {
        double barrier = barrier_min[b] + spare * barrier_ratio[b] / total_ratio;
        for (const auto& [r, ring] : by_ring) {
            double extra = barrier - ring.minimum;  // this ring's green beyond the minimum greens
            for (int p : ring.phases) {
                const PhaseTiming& t = in.phases.at(p);
                double share = ring.ratio > 0 ? ratio[p] / ring.ratio : 1.0 / static_cast<double>(ring.phases.size());
                double green = t.min_green + extra * share;
                out.phases.at(p).max_green = green;
                changes += (changes.empty() ? "" : ", ") + std::string("D") + std::to_string(p) + " " +
                           report::csv_number(t.max_green, 1) + " -> " + report::csv_number(green, 1) + " s";
            }
        }
    }
    notes.push_back(where + "splits re-timed for the counted flows (MaxGreen " + changes + ")");
    return out;
}

}  // namespace crossroads::signals
