#include "signals/counted.hpp"

#include "format/csv.hpp"
#include "signals/lanes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>

namespace crossroads::signals {

namespace {

// One approach as the map lays it out at the stop bar, and its counted flows.
struct Approach {
    std::string bound;
    std::string edge;
    double speed = 0;
    std::set<char> turns;  // the movements it has (L T R U; a U-turn follows the left, programs.hpp)
    bool turn_on_edge_l = false, turn_on_edge_r = false;  // the turn leaves from the approach edge
    LaneCount left, through, right;                       // the lane groups' own lanes (Synchro's layout)
    int map_through = 0;                                  // the map's through lanes (before any change)
    double flow_l = 0, flow_t = 0, flow_r = 0;            // veh/h, U-turns with the left
    // Car lanes of the exit each turn leaves onto (0: not known, no limit).
    int exit_lanes_l = 0, exit_lanes_r = 0;
};

// The most own lanes a turn may get: two turn lanes need two lanes to turn into (AASHTO's Green
// Book on double left turns; the FHWA Signalized Intersections guide, sec. 11.2), else the
// turning streams merge inside the junction and SUMO lets them lock it (Chattanooga 0413 on the
// cropped net: two warranted westbound left lanes onto a one-lane side street; docs/signals.md).
int turn_lane_limit(const Approach& a, char turn, const CountedTimingOptions& o) {
    int exit_lanes = turn == 'L' ? a.exit_lanes_l : a.exit_lanes_r;
    return exit_lanes > 0 ? std::min(o.max_turn_lanes, exit_lanes) : o.max_turn_lanes;
}

// The map's stop-bar layout of one approach edge: own left lanes (only L/U), through lanes
// (with the shared code for turns on them), own right lanes (only R). A bus or bicycle lane at
// the kerb carries none of the counted cars and is no lane of theirs.
void map_layout(const net::Network& net, Approach& a) {
    std::map<int, std::set<char>> by_lane;
    for (const net::Connection* c : car_connections_from(net, a.edge)) {
        char t = movement_of(*c);
        by_lane[c->from_lane].insert(t == 'U' ? 'L' : t);
    }
    for (const auto& [lane, turns] : by_lane) {
        if (turns.count('T')) {
            ++a.through.lanes;
            if (turns.count('L')) a.through.shared |= 1;
            if (turns.count('R')) a.through.shared |= 2;
        } else if (turns == std::set<char>{'L'}) {
            ++a.left.lanes;
        } else if (turns == std::set<char>{'R'}) {
            ++a.right.lanes;
        }
    }
}

// The flow ratios of the counted plan: its saturation flow, and permitted lefts weighed against
// the opposing flow as the bay warrant weighs them.
ResplitOptions resplit_options_of(const CountedTimingOptions& o) {
    ResplitOptions r;
    r.saturation_per_lane = o.saturation_per_lane;
    r.opposing_green_share = o.opposing_green_share;
    r.left_critical_headway = o.left_critical_headway;
    r.left_follow_up_headway = o.left_follow_up_headway;
    return r;
}

// The warrants: more own turn lanes where the counted turn needs them. `opposing_flow` is the
// opposing approach's through and right flow (veh/h), against which a permitted left yields.
// Returns the changes.
std::vector<LaneChange> warrant_lanes(Approach& a, int edge_lanes, double opposing_flow,
                                      const CountedTimingOptions& o) {
    std::vector<LaneChange> changes;
    auto want = [&](char turn, bool on_edge, double volume, LaneCount& count, int needed, const std::string& why) {
        if (!on_edge || needed <= count.lanes) return;
        changes.push_back({a.bound, a.edge, turn, count.lanes, needed, volume, why});
    };
    auto rule = [](const char* what, double threshold) {
        return std::string(what) + " >= " + format::csv_number(threshold, 0) + " veh/h";
    };
    // A left that waits for gaps in a lane it shares with the through traffic holds the throughs
    // behind it: it weighs as left_turn_equivalent through vehicles against the bay threshold.
    double equivalent = left_turn_equivalent(opposing_flow / o.opposing_green_share, o);
    double weighed_left = a.flow_l * equivalent;
    int left = a.flow_l >= o.dual_left_flow ? 2 : weighed_left >= o.left_bay_flow ? 1 : 0;
    int right = std::min(a.flow_r >= o.right_bay_flow ? 1 : 0, turn_lane_limit(a, 'R', o));
    std::string left_rule = left == 2 ? rule("left turn", o.dual_left_flow) : rule("left turn", o.left_bay_flow);
    if (left > turn_lane_limit(a, 'L', o)) {
        left = turn_lane_limit(a, 'L', o);
        left_rule += "; " + std::to_string(left) + ", as many as its exit has lanes to turn into";
    } else if (left == 1 && a.flow_l < o.left_bay_flow)
        left_rule = "left turn " + format::csv_number(a.flow_l, 0) + " veh/h x " + format::csv_number(equivalent, 2) +
                    " through vehicles each against " + format::csv_number(opposing_flow, 0) + " veh/h opposing (" +
                    format::csv_number(opposing_flow / o.opposing_green_share, 0) +
                    " veh/h in its green) >= " + format::csv_number(o.left_bay_flow, 0) + " veh/h";
    want('L', a.turn_on_edge_l, a.flow_l, a.left, left, left_rule);
    want('R', a.turn_on_edge_r, a.flow_r, a.right, right, rule("right turn", o.right_bay_flow));
    if (changes.empty()) return changes;
    // The layout after the change must hold at least the map's car lanes (lanes.hpp widens,
    // never narrows); a stem whose lanes the layout cannot express keeps the map.
    int l = a.left.lanes, r = a.right.lanes;
    for (const auto& c : changes) (c.turn == 'L' ? l : r) = c.lanes_after;
    if (l + a.through.lanes + r < edge_lanes) return {};
    for (const auto& c : changes) {
        if (c.turn == 'L')
            a.left.lanes = c.lanes_after, a.through.shared &= ~1;
        else
            a.right.lanes = c.lanes_after, a.through.shared &= ~2;
    }
    return changes;
}

// The crossing width for the all-red: twice the longest distance from the junction centre to
// a stop line of the site's approaches.
double crossing_width(const net::Network& net, const net::Junction& junction) {
    double radius = 0;
    for (const auto& lane_id : junction.incoming_lanes) {
        const net::Lane* lane = net.find_lane(lane_id);
        if (!lane || lane->shape.empty()) continue;
        const net::Point& p = lane->shape.back();
        radius = std::max(radius, std::hypot(p.x - junction.position.x, p.y - junction.position.y));
    }
    return 2 * radius;
}

// The traffic a left facing `opposing` waits for gaps in: its through and right turn, veh/h.
double opposing_traffic(const Approach* opposing) {
    return opposing ? opposing->flow_t + opposing->flow_r : 0;
}

bool faces_traffic(const Approach* opposing) {
    return opposing_traffic(opposing) > 0;
}

// Whether a left turn gets a protected phase (the FHWA guidance in CountedTimingOptions).
bool protect_left(const Approach& a, const Approach* opposing, const CountedTimingOptions& o) {
    if (a.flow_l <= 0) return false;
    double against = opposing_traffic(opposing);
    int lanes = opposing ? opposing->through.lanes : 0;
    double threshold = lanes >= 2 ? o.cross_product_more_lanes : o.cross_product_one_lane;
    return a.flow_l >= o.protected_left_flow || a.flow_l * against > threshold;
}

// One phase of the plan: `left` a protected left-turn phase (its own minimum green).
PhaseTiming phase(int number, int barrier, int position, bool left, double speed, double width,
                  const CountedTimingOptions& o) {
    PhaseTiming t;
    t.number = number;
    t.barrier = barrier;
    t.ring = number <= 4 ? 1 : 2;
    t.position = position;
    t.min_green = left ? o.min_green_left : o.min_green;
    t.max_green = t.min_green;  // > 0: the phase runs; resplit gives the green
    t.vehicle_extension = o.vehicle_extension;
    t.yellow = ite_yellow(speed, o);
    t.all_red = ite_all_red(width, speed, o);
    return t;
}

// Which lefts of a barrier run protected (and permitted in their through phase; choose_phasing
// picks it): those the guidance protects; and also one the guidance leaves permitted where the
// opposing left is protected anyway (pair: dual leading lefts); or every opposed left.
enum class LeftPhasing { guidance, pair, all };

// Whether `a`'s left, which the guidance leaves permitted, is one for LeftPhasing::pair:
// opposed, at least a bay's flow (left_bay_flow), facing an approach whose left the guidance
// protects.
bool pairs_with_opposing_left(const Approach* a, const Approach* opposing, const CountedTimingOptions& o) {
    if (!a || !faces_traffic(opposing) || !faces_traffic(a) || a->flow_l < o.left_bay_flow) return false;
    return !protect_left(*a, opposing, o) && protect_left(*opposing, a, o);
}

// The lane groups and phases of one barrier: approaches p (through phase base+2, its left
// base+5) and q (through base+6, its left base+1), either of which may be missing.
void barrier_phases(Intersection& in, int barrier, const Approach* p, const Approach* q, double width,
                    LeftPhasing lefts, const CountedTimingOptions& o, std::vector<std::string>& notes) {
    int base = barrier == 1 ? 0 : 2;
    auto add = [&](const Approach* a, const Approach* opposing, int through_phase, int left_phase) {
        if (!a) return;
        in.phases[through_phase] = phase(through_phase, barrier, 2, false, a->speed, width, o);
        for (char turn : {'T', 'R'})
            if (a->turns.count(turn)) {
                LaneGroup g;
                g.approach = a->bound;
                g.turn = turn;
                g.protected_phases = {through_phase};
                g.allow_rtor = turn == 'R';
                in.lane_groups.push_back(g);
            }
        if (a->turns.count('R')) in.allow_rtor[a->bound + "R"] = true;
        if (!a->turns.count('L')) return;
        LaneGroup left;
        left.approach = a->bound;
        left.turn = 'L';
        bool opposed = faces_traffic(opposing);
        bool guided = opposed && protect_left(*a, opposing, o);
        bool paired = lefts == LeftPhasing::pair && pairs_with_opposing_left(a, opposing, o);
        bool every = lefts == LeftPhasing::all && a->flow_l > 0;
        if (!opposed) {
            left.protected_phases = {through_phase};
        } else if (guided || paired || every) {
            in.phases[left_phase] = phase(left_phase, barrier, 1, true, a->speed, width, o);
            left.protected_phases = {left_phase};
            left.permitted_phases = {through_phase};
            std::string why = guided ? ""
                              : paired
                                  ? ", beside " + opposing->bound + "L: dual lefts"
                                  : ", not waiting for gaps in " + format::csv_number(opposing_traffic(opposing), 0) +
                                        " veh/h: a shorter cycle";
            notes.push_back(a->bound + "L protected (" + format::csv_number(a->flow_l, 0) + " veh/h" + why + ")");
        } else {
            left.permitted_phases = {through_phase};
        }
        in.lane_groups.push_back(left);
    };
    add(p, q, base + 2, base + 5);
    add(q, p, base + 6, base + 1);
}

// The left-turn phasing of both barriers whose Webster optimum cycle (at least the cycle its
// minimum greens and clearances need) is the shortest (HCM 6th ed. ch. 19: the critical-lane
// method compares phasing plans by their critical flow ratios and lost time), `with_lanes`
// being the plan with its lane counts and no phases yet. Per barrier, against the other's
// choice: dual leading lefts where the guidance protects one left and not the facing one
// (LeftPhasing::pair: its ring then has as many phases as the other, so it costs no cycle while
// the other ring is critical, and the left no longer waits for gaps; it wins a tie); the
// guidance's; every opposed left protected, only where shorter (a permitted left that weighs as
// many throughs, E_L, sets its phase's green). Where no cycle serves the flows, the lower
// critical flow ratio decides. `notes` gets the choice's notes.
Intersection choose_phasing(const Intersection& with_lanes, const std::array<const Approach*, 4>& legs, double width,
                            const GroupVolumes& flows, const CountedTimingOptions& o, std::vector<std::string>& notes) {
    // legs: barrier 1's p and q, then barrier 2's.
    std::array<LeftPhasing, 2> lefts{LeftPhasing::guidance, LeftPhasing::guidance};
    auto build = [&](const std::array<LeftPhasing, 2>& l, std::vector<std::string>& out_notes) {
        Intersection in = with_lanes;
        barrier_phases(in, 1, legs[0], legs[1], width, l[0], o, out_notes);
        barrier_phases(in, 2, legs[2], legs[3], width, l[1], o, out_notes);
        return in;
    };
    // Webster's optimum, or the cycle the phases' minimums need where that is longer (a left
    // phase in a short cycle takes its minimum from the others); then, where no cycle serves
    // the flows, the critical flow ratio.
    auto score = [&](const std::array<LeftPhasing, 2>& l) {
        std::vector<std::string> ignored;
        Intersection plan = build(l, ignored);
        CriticalPath path = critical_path(plan, flows, resplit_options_of(o));
        double optimum = webster_cycle(path.flow_ratio, path.lost_time, o).optimum;
        return std::pair{std::max(optimum, minimum_cycle(plan)), path.flow_ratio};
    };
    for (int b = 0; b < 2; ++b) {
        const Approach *p = legs[2 * b], *q = legs[2 * b + 1];
        std::vector<LeftPhasing> candidates;
        if (pairs_with_opposing_left(p, q, o) || pairs_with_opposing_left(q, p, o))
            candidates.push_back(LeftPhasing::pair);
        candidates.push_back(LeftPhasing::guidance);
        if (p && q) candidates.push_back(LeftPhasing::all);
        auto trial = lefts;
        std::pair<double, double> best;
        for (size_t i = 0; i < candidates.size(); ++i) {
            trial[b] = candidates[i];
            auto s = score(trial);
            bool shorter = s.first < best.first - 1e-9 || (s.first == best.first && s.second < best.second - 1e-9);
            if (i == 0 || shorter) lefts[b] = candidates[i], best = s;
        }
    }
    return build(lefts, notes);
}

LaneCount& lanes_of(Approach& a, char turn) {
    return turn == 'L' ? a.left : turn == 'R' ? a.right : a.through;
}

// Whether one more lane may serve `turn` of `a`: a turn that leaves from the approach edge up to
// dual turn lanes, the through one lane over the map's (a flare at the stop line).
bool can_widen(const Approach& a, char turn, const CountedTimingOptions& o) {
    if (turn == 'L') return a.turn_on_edge_l && a.flow_l > 0 && a.left.lanes < turn_lane_limit(a, 'L', o);
    if (turn == 'R') return a.turn_on_edge_r && a.flow_r > 0 && a.right.lanes < turn_lane_limit(a, 'R', o);
    return a.flow_t > 0 && a.through.lanes > 0 && a.through.lanes < a.map_through + o.max_added_through_lanes;
}

// One more lane for `turn` of `a` (a turn that shared the through lane gets a lane of its own),
// written into the plan's lane counts.
void add_lane(Intersection& in, Approach& a, char turn) {
    ++lanes_of(a, turn).lanes;
    if (turn == 'L') a.through.shared &= ~1;
    if (turn == 'R') a.through.shared &= ~2;
    in.lane_counts[a.bound + "L"] = a.left;
    in.lane_counts[a.bound + "T"] = a.through;
    in.lane_counts[a.bound + "R"] = a.right;
}

// The capacity the counted flows need: while Webster's optimum cycle for the lanes is over the
// longest cycle (the critical flow ratios leave too little of it to the lost time), the lane
// group whose one more lane lowers the critical flow ratio Y most gets it, one lane at a time.
// Each change joins the warrants' in `changes` (one entry per approach and turn).
void widen_for_cycle(Intersection& in, std::map<std::string, Approach>& approaches, const GroupVolumes& flows,
                     const CountedTimingOptions& o, std::vector<LaneChange>& changes) {
    ResplitOptions resplit_options = resplit_options_of(o);
    for (int added = 0; added < o.max_capacity_lanes; ++added) {
        CriticalPath path = critical_path(in, flows, resplit_options);
        WebsterCycle now = webster_cycle(path.flow_ratio, path.lost_time, o);
        if (now.optimum <= o.max_cycle) return;
        Approach* best = nullptr;
        char best_turn = 0;
        double best_ratio = path.flow_ratio;
        for (auto& [bound, a] : approaches)
            for (char turn : {'L', 'T', 'R'}) {
                if (!can_widen(a, turn, o)) continue;
                Approach trial_approach = a;
                Intersection trial = in;
                add_lane(trial, trial_approach, turn);
                double ratio = critical_path(trial, flows, resplit_options).flow_ratio;
                if (ratio < best_ratio - 1e-9) best = &a, best_turn = turn, best_ratio = ratio;
            }
        if (!best) return;
        int before = lanes_of(*best, best_turn).lanes;
        add_lane(in, *best, best_turn);
        std::string why = "Webster's optimum cycle " +
                          (std::isfinite(now.optimum) ? format::csv_number(now.optimum, 0) + " s" : "unbounded") +
                          " > " + format::csv_number(o.max_cycle, 0) + " s: critical flow ratio " +
                          format::csv_number(path.flow_ratio, 2) + " -> " + format::csv_number(best_ratio, 2);
        double volume = best_turn == 'L' ? best->flow_l : best_turn == 'R' ? best->flow_r : best->flow_t;
        auto same = std::find_if(changes.begin(), changes.end(),
                                 [&](const LaneChange& c) { return c.approach == best->bound && c.turn == best_turn; });
        if (same == changes.end())
            changes.push_back({best->bound, best->edge, best_turn, before, before + 1, volume, why});
        else
            same->lanes_after = before + 1, same->reason += "; " + why;
    }
}

// `in` with MaxGreen = `factor` x the green of `webster` (at least MinGreen), the shorter rings
// of a barrier given the difference on their last phase (so the rings end together, as the
// stages of programs.hpp need). Returns the nominal cycle: the barriers' lengths added up.
double actuated_maxima(const Intersection& webster, double factor, Intersection& in) {
    in = webster;
    for (auto& [n, t] : in.phases) t.max_green = std::max(t.min_green, t.max_green * factor);
    std::map<int, std::map<int, double>> ring_length;
    std::map<int, std::map<int, int>> last;  // barrier -> ring -> the phase of highest position
    for (const auto& [n, t] : in.phases) {
        ring_length[t.barrier][t.ring] += t.split();
        int& l = last[t.barrier][t.ring];
        if (!l || in.phases.at(l).position < t.position) l = n;
    }
    double cycle = 0;
    for (const auto& [b, rings] : ring_length) {
        double longest = 0;
        for (const auto& [r, length] : rings) longest = std::max(longest, length);
        for (const auto& [r, length] : rings) in.phases.at(last[b][r]).max_green += longest - length;
        cycle += longest;
    }
    return cycle;
}

}  // namespace

double ite_yellow(double speed, const CountedTimingOptions& o) {
    if (speed <= 0) return 3.0;
    return std::clamp(o.reaction_time + speed / (2 * o.deceleration), 3.0, 6.0);
}

double ite_all_red(double width, double speed, const CountedTimingOptions& o) {
    if (speed <= 0) return 1.0;
    return std::clamp((width + o.vehicle_length) / speed, 1.0, 3.0);
}

double left_turn_equivalent(double opposing_flow, const CountedTimingOptions& o) {
    return signals::left_turn_equivalent(opposing_flow, o.saturation_per_lane, o.left_critical_headway,
                                         o.left_follow_up_headway);
}

WebsterCycle webster_cycle(double flow_ratio, double lost_time, const CountedTimingOptions& o) {
    WebsterCycle w;
    w.flow_ratio = flow_ratio;
    w.lost_time = lost_time;
    w.optimum = flow_ratio < 1 ? (1.5 * lost_time + 5) / (1 - flow_ratio) : std::numeric_limits<double>::infinity();
    w.over_capacity = flow_ratio >= o.max_flow_ratio;
    w.cycle = w.over_capacity ? o.max_cycle : std::clamp(w.optimum, o.min_cycle, o.max_cycle);
    w.clamped = w.cycle != w.optimum;
    return w;
}

// One approach's edge, movements, and the turns that leave from that edge with their exits' lanes.
Approach approach_of(const net::Network& net, const std::string& bound,
                     const std::vector<const movements::MappedMovement*>& moves) {
    Approach a;
    a.bound = bound;
    a.edge = approach_edge(moves);
    for (const auto* m : moves) {
        char t = m->movement;
        a.turns.insert(t);
        if (m->from_edge != a.edge || (t != 'L' && t != 'R')) continue;
        const net::Edge* exit = net.find_edge(m->to_edge);
        int exit_lanes = exit ? exit->car_lanes() : 0;
        (t == 'L' ? a.turn_on_edge_l : a.turn_on_edge_r) = true;
        int& most = t == 'L' ? a.exit_lanes_l : a.exit_lanes_r;
        most = std::max(most, exit_lanes);
    }
    return a;
}

CountedSite counted_plan(const net::Network& net, const sites::SiteJunction& site,
                         const std::vector<movements::MappedMovement>& moves, const GroupVolumes& flows,
                         const CountedTimingOptions& o) {
    CountedSite out;
    out.intersection = site.intersection;
    out.junction = site.junction;
    Intersection& in = out.plan;
    in.id = timing_id(site);

    // The approaches, their lanes and flows (and the warrants' lanes).
    std::map<std::string, std::vector<const movements::MappedMovement*>> by_bound;
    for (const auto& m : moves) by_bound[m.approach].push_back(&m);
    std::map<std::string, Approach> approaches;
    for (const auto& [bound, list] : by_bound) {
        Approach a = approach_of(net, bound, list);
        const net::Edge* edge = net.find_edge(a.edge);
        if (!edge) continue;
        a.speed = edge->speed();
        a.flow_l = volume_of(flows, bound + "L") + volume_of(flows, bound + "U");
        a.flow_t = volume_of(flows, bound + "T");
        a.flow_r = volume_of(flows, bound + "R");
        map_layout(net, a);
        a.map_through = a.through.lanes;
        if (o.add_lanes) {
            double opposing = opposing_flow(flows, bound);
            auto changes = warrant_lanes(a, edge->car_lanes(), opposing, o);
            out.lanes.insert(out.lanes.end(), changes.begin(), changes.end());
        }
        in.lane_counts[bound + "L"] = a.left;
        in.lane_counts[bound + "T"] = a.through;
        in.lane_counts[bound + "R"] = a.right;
        approaches[bound] = a;
    }
    auto find = [&](const char* bound) -> const Approach* {
        auto it = approaches.find(bound);
        return it == approaches.end() ? nullptr : &it->second;
    };
    // Barrier 1 is the axis with more counted flow.
    auto total = [&](const char* a, const char* b) {
        double sum = 0;
        for (const Approach* x : {find(a), find(b)})
            if (x) sum += x->flow_l + x->flow_t + x->flow_r;
        return sum;
    };
    bool east_west_first = total("EB", "WB") >= total("NB", "SB");
    const net::Junction* junction = net.find_junction(site.junction);
    double width = junction ? crossing_width(net, *junction) : 20.0;
    std::array<const Approach*, 4> legs =
        east_west_first ? std::array<const Approach*, 4>{find("EB"), find("WB"), find("NB"), find("SB")}
                        : std::array<const Approach*, 4>{find("NB"), find("SB"), find("EB"), find("WB")};
    in = choose_phasing(in, legs, width, flows, o, out.notes);
    if (o.add_lanes) widen_for_cycle(in, approaches, flows, o, out.lanes);

    // The cycle (Webster) and the greens (resplit), then the actuated maxima.
    ResplitOptions resplit_options = resplit_options_of(o);
    CriticalPath path = critical_path(in, flows, resplit_options);
    out.webster = webster_cycle(path.flow_ratio, path.lost_time, o);
    in.plan.control_type = 1;
    in.plan.cycle = out.webster.cycle;
    std::vector<std::string> notes;
    in = resplit(in, flows, resplit_options, notes);
    const Intersection webster = in;
    out.cycle = actuated_maxima(webster, o.max_green_factor, in);
    if (out.cycle > o.max_cycle && out.cycle > out.webster.cycle) {
        // The maxima would stretch the cycle past its limit: less head room, same shares.
        double factor = 1 + (o.max_green_factor - 1) * std::max(0.0, o.max_cycle - out.webster.cycle) /
                                (out.cycle - out.webster.cycle);
        out.cycle = actuated_maxima(webster, factor, in);
    }
    in.plan.cycle = out.cycle;
    return out;
}

CountedTiming timing_from_counts(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                 const SiteVolumes& volumes, const Classifier& classify,
                                 const CountedTimingOptions& options) {
    CountedTiming out;
    for (const auto& site : sites) {
        std::set<std::string> group{site.junction};
        group.insert(site.extra_junctions.begin(), site.extra_junctions.end());
        bool signalised = false;
        for (const auto& id : group)
            if (const net::Junction* j = net.find_junction(id))
                for (const auto& e : j->incoming_edges)
                    for (const net::Connection* c : net.connections_from(e)) signalised = signalised || !c->tl.empty();
        if (!signalised) continue;
        auto flows = volumes.find(site.intersection);
        CountedSite plan = counted_plan(net, site, classify(net, site),
                                        flows == volumes.end() ? GroupVolumes{} : flows->second, options);
        if (plan.webster.over_capacity)
            out.notes.push_back("signals: intersection " + site.intersection + ": the counted flows need " +
                                format::csv_number(100 * plan.webster.flow_ratio, 0) +
                                "% of the green (critical flow ratios); the cycle is the maximum, " +
                                format::csv_number(options.max_cycle, 0) + " s");
        Intersection lanes_only = plan.plan;
        std::set<std::string> changed;
        for (const auto& c : plan.lanes) changed.insert(c.approach);
        for (auto it = lanes_only.lane_counts.begin(); it != lanes_only.lane_counts.end();)
            it = changed.count(it->first.substr(0, it->first.size() - 1)) ? std::next(it)
                                                                          : lanes_only.lane_counts.erase(it);
        out.timing.intersections[plan.plan.id] = plan.plan;
        out.lane_timing.intersections[plan.plan.id] = std::move(lanes_only);
        out.sites.push_back(std::move(plan));
    }
    return out;
}

}  // namespace crossroads::signals
