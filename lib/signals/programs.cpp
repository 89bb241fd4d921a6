#include "signals/programs.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "sumo/xml.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <optional>
#include <sstream>

namespace crossroads::signals {
namespace fs = std::filesystem;

namespace {

// What one link of the light does: the timed movements it belongs to.
struct LinkPlan {
    std::vector<const LaneGroup*> own;    // lane groups of the movements the link carries
    const LaneGroup* followed = nullptr;  // the group it follows when it has none of its own
    std::string follow_name;              // the movement it stands for when following
    bool follow_fully = false;            // a right turn in the through's group takes its G too
    bool allow_rtor = false;              // Allow RTOR of its own column (right turns)
    char turn = 'T';
    bool through = false;
    std::string lane;  // the incoming lane (for max-gap)
};

struct Stage {
    std::vector<int> phases;  // one per ring, the NEMA phases running
    double green = 0;
    double yellow = 0;
    double all_red = 0;
    double min_green = 0;
    double max_green = 0;
    bool fixed = false;        // pretimed or maximum recall: always its green
    bool coordinated = false;  // holds a coordinated (reference) phase of an actuated-coordinated plan
    std::string name;
};

bool contains(const std::vector<int>& list, int value) {
    return std::find(list.begin(), list.end(), value) != list.end();
}

std::string join(const std::vector<int>& list, const char* separator) {
    std::string out;
    for (size_t i = 0; i < list.size(); ++i) out += (i ? separator : "") + std::to_string(list[i]);
    return out;
}

std::string format_seconds(double value) {
    std::ostringstream s;
    s.precision(10);
    s << std::round(value * 100.0) / 100.0;
    return s.str();
}

// The state of a link while the phases `running` are green.
char green_state(const LinkPlan& link, const std::vector<int>& running, bool rtor_option) {
    char state = 'r';
    auto serves = [&](const std::vector<int>& phases) {
        return std::any_of(phases.begin(), phases.end(), [&](int p) { return contains(running, p); });
    };
    for (const LaneGroup* g : link.own) {
        if (serves(g->protected_phases)) return 'G';
        if (serves(g->permitted_phases)) state = 'g';
    }
    if (state == 'r' && link.followed) {
        if (serves(link.followed->protected_phases))
            state = link.follow_fully ? 'G' : 'g';
        else if (serves(link.followed->permitted_phases))
            state = 'g';
    }
    if (state == 'r' && rtor_option && link.turn == 'R') {
        bool rtor = link.allow_rtor ||
                    std::any_of(link.own.begin(), link.own.end(), [](const LaneGroup* g) { return g->allow_rtor; });
        if (rtor) state = 's';
    }
    return state;
}

bool is_green(char c) {
    return c == 'G' || c == 'g';
}

// tl link index -> the junction's request index: the junction's own link order is its incoming
// lanes in incLanes order, each lane's connections in file order. netconvert numbers a light's
// links the same way, but a net edited afterwards (edges removed with --remove-edges) keeps the
// light's old numbers with gaps, so the two are mapped, not assumed equal. None when a link of
// the junction is on another light or two share a tl index.
std::optional<std::map<int, int>> request_index(const net::Network& net, const net::Junction& junction,
                                                const std::string& tl) {
    std::map<int, int> out;
    int k = 0;
    for (const auto& lane_id : junction.incoming_lanes) {
        const net::Edge* edge = net.edge_of_lane(lane_id);
        const net::Lane* lane = net.find_lane(lane_id);
        if (!edge || !lane) return std::nullopt;
        for (const net::Connection* c : net.connections_from(edge->id)) {
            if (c->from_lane != lane->index) continue;
            if (c->tl != tl || out.count(c->link_index)) return std::nullopt;
            out[c->link_index] = k++;
        }
    }
    return out;
}

// The steps below each do one part of build_programs for one site. A step that finds the
// timing cannot drive the site's light returns why, and netconvert's program stays.
using KeepReason = std::optional<std::string>;

// What the steps of one site share, filled in step by step in the order build_programs runs
// them. Warnings go straight to the set's list so their order is the order they were found in.
struct SiteBuild {
    SiteBuild(const net::Network& n, const sites::SiteJunction& s, const BuildOptions& o, std::vector<std::string>& w)
        : net(n), site(s), options(o), warnings(w), signal_id(timing_id(s)) {}
    const net::Network& net;
    const sites::SiteJunction& site;
    const BuildOptions& options;
    std::vector<std::string>& warnings;
    std::string signal_id;
    const Intersection* in = nullptr;  // the site's timing
    std::set<std::string> group;       // the junctions of the site
    std::string tl;                    // the one light that controls them
    int n_links = 0;
    std::map<int, const net::Connection*> links;  // tl link index -> its (first) connection
    std::vector<LinkPlan> plan;                   // per tl link
    std::vector<bool> covered;                    // per tl link: some movement uses it
    std::map<std::string, std::string> approach_of_edge;
    const net::Junction* single = nullptr;       // the one junction the light controls, if so
    std::optional<std::map<int, int>> requests;  // set when `single`'s foes hold for tl links
    std::vector<Stage> stages;
    size_t start = 0;                 // the stage Synchro's offset refers to
    std::vector<std::string> states;  // per stage, its green state
    std::vector<std::string> notes;   // timing notes, warned about after the cycle
};

std::string comma_list(const std::set<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The timing of the site and the one light that controls its junctions (and no other).
KeepReason resolve_light(SiteBuild& b, const Timing& timing, const std::set<std::string>& programmed_tls) {
    b.in = timing.find(b.signal_id);
    if (!b.in) return "the timing file has no INTID '" + b.signal_id + "'";
    b.group = {b.site.junction};
    b.group.insert(b.site.extra_junctions.begin(), b.site.extra_junctions.end());
    std::set<std::string> tls;
    for (const auto& id : b.group) {
        const net::Junction* j = b.net.find_junction(id);
        if (!j) return "junction " + id + " is not in the network";
        for (const auto& e : j->incoming_edges)
            for (const net::Connection* c : b.net.connections_from(e))
                if (!c->tl.empty()) tls.insert(c->tl);
    }
    if (tls.empty())
        return std::string("no traffic light controls the junction in the network (it is not signalised there)");
    if (tls.size() > 1) return "its links belong to several traffic lights (" + comma_list(tls) + ")";
    b.tl = *tls.begin();
    if (programmed_tls.count(b.tl)) return "traffic light " + b.tl + " already got a program from another site";
    return std::nullopt;
}

// Every link of the light, and whether it lies inside the site.
KeepReason take_link_inventory(SiteBuild& b) {
    std::set<std::string> outside;
    for (const auto& c : b.net.connections()) {
        if (c.tl != b.tl || c.link_index < 0) continue;
        b.n_links = std::max(b.n_links, c.link_index + 1);
        const net::Edge* from = b.net.find_edge(c.from);
        if (from && from->function == net::EdgeFunction::normal && !b.group.count(from->to)) outside.insert(from->to);
        if (!b.links.count(c.link_index)) b.links[c.link_index] = &c;
    }
    for (const auto& logic : b.net.tl_logics())
        if (logic.id == b.tl && !logic.phases.empty())
            b.n_links = std::max(b.n_links, static_cast<int>(logic.phases.front().state.size()));
    if (!outside.empty())
        return "traffic light " + b.tl + " also controls junction(s) " + comma_list(outside) + " outside the site";
    return std::nullopt;
}

// The tl links of a movement: the connections from its from edge to its to edge, through
// further junctions of the site where it crosses several. Only the shortest paths count
// (fewest connections, as classify_site finds them), so a detour through a neighbouring
// junction of the group adds no links.
std::set<int> movement_links(const SiteBuild& b, const movements::MappedMovement& m) {
    std::set<int> indices;
    size_t shortest = 0;
    std::vector<const net::Connection*> path;
    std::set<std::string> visited{m.from_edge};
    std::function<void(const std::string&)> walk = [&](const std::string& edge) {
        if (path.size() >= 4 || (shortest && path.size() + 1 > shortest)) return;
        for (const net::Connection* c : b.net.connections_from(edge)) {
            if (visited.count(c->to)) continue;
            path.push_back(c);
            if (c->to == m.to_edge) {
                if (!shortest || path.size() < shortest) {
                    shortest = path.size();
                    indices.clear();
                }
                for (const net::Connection* p : path)
                    if (p->tl == b.tl && p->link_index >= 0) indices.insert(p->link_index);
            } else {
                const net::Edge* next = b.net.find_edge(c->to);
                if (next && b.group.count(next->to)) {
                    visited.insert(c->to);
                    walk(c->to);
                    visited.erase(c->to);
                }
            }
            path.pop_back();
        }
    };
    walk(m.from_edge);
    return indices;
}

// Marks the links of movement `m` as its: timed by its own lane group `own`, or following
// `followed` where the timing does not list it. Returns how many links got a timed group.
int assign_movement_links(SiteBuild& b, const movements::MappedMovement& m, const std::set<int>& indices,
                          const LaneGroup* own, const LaneGroup* followed) {
    int timed_links = 0;
    for (int i : indices) {
        LinkPlan& link = b.plan[static_cast<size_t>(i)];
        b.covered[static_cast<size_t>(i)] = true;
        link.turn = m.movement;
        link.through = link.through || m.movement == 'T';
        if (own) {
            if (std::find(link.own.begin(), link.own.end(), own) == link.own.end()) link.own.push_back(own);
            ++timed_links;
        } else if (followed && !link.followed) {
            link.followed = followed;
            link.follow_name = followed->name();
            // Synchro writes a right turn that shares the through lanes with no phase of
            // its own: it runs with the through group, protected when that is.
            link.follow_fully = m.movement == 'R' && followed->turn == 'T';
        }
        if (m.movement == 'R') {
            auto rtor = b.in->allow_rtor.find(m.approach + "R");
            if (rtor != b.in->allow_rtor.end()) link.allow_rtor = link.allow_rtor || rtor->second;
        }
    }
    return timed_links;
}

// Movements of the site (the counts' mapping), each onto the tl links it uses.
KeepReason plan_movement_links(SiteBuild& b, const Classifier& classify) {
    std::vector<movements::MappedMovement> moves = classify(b.net, b.site);
    b.plan.assign(static_cast<size_t>(b.n_links), LinkPlan{});
    b.covered.assign(static_cast<size_t>(b.n_links), false);
    for (auto [index, c] : b.links)
        b.plan[static_cast<size_t>(index)].lane = c->from + "_" + std::to_string(c->from_lane);
    std::set<std::string> matched_groups;
    std::vector<std::string> untimed;
    int timed_links = 0;
    for (const auto& m : moves) {
        b.approach_of_edge.emplace(m.from_edge, m.approach);
        std::set<int> indices = movement_links(b, m);
        const LaneGroup* own = b.in->find_group(m.approach, m.movement);
        const LaneGroup* followed = nullptr;
        if (!own) {
            // A movement the timing does not list: a U-turn goes with its approach's left,
            // anything else with the through, yielding.
            if (m.movement == 'U') followed = b.in->find_group(m.approach, 'L');
            if (!followed) followed = b.in->find_group(m.approach, 'T');
            if (!indices.empty())
                untimed.push_back(m.approach + std::string(1, m.movement) +
                                  (followed ? " follows " + followed->name() : " stays red"));
        } else {
            matched_groups.insert(own->name());
        }
        timed_links += assign_movement_links(b, m, indices, own, followed);
    }
    if (matched_groups.empty() || timed_links == 0)
        return "no movement of the timing (" + std::to_string(b.in->lane_groups.size()) +
               " lane groups) matches a signalised movement of the junction";
    for (const auto& g : b.in->lane_groups)
        if (!matched_groups.count(g.name()))
            b.warnings.push_back("signals: intersection " + b.site.intersection + " (signal " + b.signal_id +
                                 "): lane group " + g.name() + " has no movement in the network; left out");
    if (!untimed.empty()) {
        std::string list;
        for (const auto& u : untimed) list += (list.empty() ? "" : "; ") + u;
        b.warnings.push_back("signals: intersection " + b.site.intersection + ": movements without timing: " + list);
    }
    return std::nullopt;
}

// Links no movement covers (e.g. pedestrian crossings, lanes the mapping left out) follow
// their approach's through where there is one, else stay red.
void follow_uncovered_links(SiteBuild& b) {
    std::vector<int> red_links;
    for (int i = 0; i < b.n_links; ++i) {
        if (b.covered[static_cast<size_t>(i)]) continue;
        LinkPlan& link = b.plan[static_cast<size_t>(i)];
        auto c = b.links.find(i);
        const LaneGroup* followed = nullptr;
        if (c != b.links.end()) {
            auto approach = b.approach_of_edge.find(c->second->from);
            if (approach != b.approach_of_edge.end()) followed = b.in->find_group(approach->second, 'T');
            if (auto t = net::turn_from_dir(c->second->dir)) link.turn = net::turn_letter(*t);
        }
        if (followed) {
            link.followed = followed;
            link.follow_name = followed->name();
        } else {
            red_links.push_back(i);
        }
    }
    if (!red_links.empty())
        b.warnings.push_back("signals: intersection " + b.site.intersection + ": tl " + b.tl + " links " +
                             join(red_links, ",") + " belong to no timed movement and stay red");
}

// Foe relations for the 'G' check, where the light controls one junction (a site may hold
// more, unsignalised or on other lights) whose links all map to the light's (request_index).
void find_foe_relations(SiteBuild& b) {
    std::set<std::string> controlled;
    for (const auto& [index, c] : b.links)
        if (const net::Edge* from = b.net.find_edge(c->from)) controlled.insert(from->to);
    b.single = controlled.size() == 1 ? b.net.find_junction(*controlled.begin()) : nullptr;
    if (b.single) b.requests = request_index(b.net, *b.single, b.tl);
}

// The junction's foe and yield relations between two tl links (false for a link the junction
// does not switch).
bool link_foes(const SiteBuild& b, int i, int j) {
    auto x = b.requests->find(i), y = b.requests->find(j);
    return x != b.requests->end() && y != b.requests->end() && b.single->foes(x->second, y->second);
}
bool link_yields(const SiteBuild& b, int i, int j) {
    auto x = b.requests->find(i), y = b.requests->find(j);
    return x != b.requests->end() && y != b.requests->end() && b.single->yields(x->second, y->second);
}

bool holds_reference_phase(const Stage& s, const TimingPlan& tp) {
    return std::any_of(s.phases.begin(), s.phases.end(), [&](int p) { return contains(tp.reference_phases, p); });
}

// Yellow, all-red, minimum and maximum of stage `i` of a barrier's stages `local`: the
// phases that end with the stage give its clearance, those that start and end with it its
// minimum and maximum.
void time_stage(const Intersection& in, std::vector<Stage>& local, size_t i) {
    const size_t k = local.size();
    Stage& s = local[i];
    std::vector<int> ending, starting;
    for (int p : s.phases) {
        if (i + 1 == k || !contains(local[i + 1].phases, p)) ending.push_back(p);
        if (i == 0 || !contains(local[i - 1].phases, p)) starting.push_back(p);
    }
    for (int p : ending) {
        const PhaseTiming& t = in.phases.at(p);
        s.yellow = std::max(s.yellow, t.yellow);
        s.all_red = std::max(s.all_red, t.all_red);
        if (i + 1 < k) s.green = std::max(s.green, t.max_green);
    }
    for (int p : starting) {
        const PhaseTiming& t = in.phases.at(p);
        // A phase that stays green into the next stage has time there too: its
        // minimum does not hold this stage open.
        if (!contains(ending, p)) continue;
        double min = t.min_green;
        if (t.recall == 3) min = std::max(min, t.walk + t.dont_walk);  // pedestrian recall
        s.min_green = std::max(s.min_green, min);
        s.max_green = std::max(s.max_green, t.max_green);
        if (t.recall == 2) s.fixed = true;  // maximum recall
    }
}

// The stages of one barrier: its rings side by side, phase by phase in their order; the last
// stage takes what is left of the barrier's (longer ring's) length.
std::vector<Stage> barrier_stages(SiteBuild& b, int barrier, std::map<int, std::vector<int>>& by_ring) {
    const Intersection& in = *b.in;
    const TimingPlan& tp = in.plan;
    bool coordinated = tp.control_type == 3 && !tp.reference_phases.empty();
    bool pretimed = tp.control_type == 0;
    size_t k = 0;
    double length = 0;
    for (auto& [ring, list] : by_ring) {
        std::sort(list.begin(), list.end(),
                  [&](int x, int y) { return in.phases.at(x).position < in.phases.at(y).position; });
        k = std::max(k, list.size());
        double sum = 0;
        for (int p : list) sum += in.phases.at(p).split();
        if (length > 0 && std::fabs(sum - length) > 0.05)
            b.notes.push_back("barrier " + std::to_string(barrier) + " rings differ in length (" +
                              format_seconds(length) + " s, " + format_seconds(sum) + " s); the longer is kept");
        length = std::max(length, sum);
    }
    std::vector<Stage> local(k);
    for (size_t i = 0; i < k; ++i)
        for (auto& [ring, list] : by_ring) local[i].phases.push_back(list[std::min(i, list.size() - 1)]);
    double used_time = 0;
    for (size_t i = 0; i < k; ++i) {
        Stage& s = local[i];
        time_stage(in, local, i);
        if (i + 1 == k) s.green = length - used_time - s.yellow - s.all_red;
        used_time += s.green + s.yellow + s.all_red;
        if (s.green < std::max(1.0, s.min_green)) {
            b.notes.push_back("stage " + join(s.phases, "+") + " had " + format_seconds(s.green) +
                              " s of green left in its barrier; it gets its minimum");
            s.green = std::max(1.0, s.min_green);
        }
        if (pretimed) s.fixed = true;
        if (coordinated && holds_reference_phase(s, tp)) s.coordinated = true;
        s.name = join(s.phases, "+");
    }
    return local;
}

// Stages per barrier (the flattening documented in programs.hpp).
void build_stages(SiteBuild& b) {
    std::set<int> used_set;
    for (int p : b.in->used_phases()) used_set.insert(p);
    std::map<int, std::map<int, std::vector<int>>> rings;  // barrier -> ring -> phases by position
    for (int p : used_set) {
        const PhaseTiming& t = b.in->phases.at(p);
        rings[t.barrier][t.ring].push_back(p);
    }
    for (auto& [barrier, by_ring] : rings) {
        std::vector<Stage> local = barrier_stages(b, barrier, by_ring);
        b.stages.insert(b.stages.end(), local.begin(), local.end());
    }
}

// Keep Synchro's cycle: a difference goes to the coordinated stage (or the last one).
void keep_cycle(SiteBuild& b) {
    const TimingPlan& tp = b.in->plan;
    double total = 0;
    for (const auto& s : b.stages) total += s.green + s.yellow + s.all_red;
    for (size_t i = 0; i < b.stages.size(); ++i) {
        if (holds_reference_phase(b.stages[i], tp)) {
            b.start = i;
            break;
        }
    }
    if (std::fabs(total - tp.cycle) > 0.05) {
        bool has_reference =
            std::any_of(b.stages.begin(), b.stages.end(), [&](const Stage& s) { return holds_reference_phase(s, tp); });
        Stage& absorb = has_reference ? b.stages[b.start] : b.stages.back();
        double green = absorb.green + tp.cycle - total;
        b.notes.push_back("the splits add up to " + format_seconds(total) + " s, the cycle is " +
                          format_seconds(tp.cycle) + " s; stage " + absorb.name + " takes the difference");
        if (green >= std::max(1.0, absorb.min_green)) absorb.green = green;
    }
    for (const auto& n : b.notes)
        b.warnings.push_back("signals: intersection " + b.site.intersection + " (signal " + b.signal_id + "): " + n);
}

// A green turn that crosses a 'G' through stream yields, and so does every green link that
// the junction's own logic makes yield to another 'G' link: two lanes that merge into one
// exit lane behind the junction (with both 'G' SUMO lets them drive into each other and
// brakes at 9 m/s^2 when it notices; netconvert's programs make one 'g'). That holds for a
// link of a lane that fans out over several exit lanes too: only the link onto the shared
// exit lane yields, the lane's other links keep their 'G' (a map's 2 lanes onto 3 as
// 0 -> 0 and 1, 1 -> 1 and 2 merge at exit lane 1; the stop-bar lanes of lanes.hpp fan out
// onto exit lanes of their own and never yield). This is the rule greens.hpp checks, so no
// program we write fails it.
void yield_to_foes(const SiteBuild& b, std::string& state) {
    for (int i = 0; i < b.n_links; ++i) {
        if (state[static_cast<size_t>(i)] != 'G') continue;
        bool turn = !b.plan[static_cast<size_t>(i)].through;
        for (int j = 0; j < b.n_links; ++j) {
            if (j == i || state[static_cast<size_t>(j)] != 'G') continue;
            bool crosses_through = turn && b.plan[static_cast<size_t>(j)].through && link_foes(b, i, j);
            if (crosses_through || link_yields(b, i, j)) {
                state[static_cast<size_t>(i)] = 'g';
                break;
            }
        }
    }
}

// Right turn on red ('s') where the timing allows it. Not on a left-hand net: there the right
// turn crosses oncoming traffic (SUMO refuses the program: two links that each yield to the
// other), and turning on red is forbidden in most left-hand countries.
bool turn_on_red(const SiteBuild& b) {
    return b.options.right_turn_on_red && !b.net.lefthand();
}

// A right turn on red ('s') waits only for the foes its response row names, and those rows
// come from netconvert's program: a foe it never shared a green with there (the cross
// street's through, into the same exit) it would not see. No RTOR in that stage (greens.hpp
// would refuse the program).
void drop_unseen_rtor(const SiteBuild& b, std::string& state) {
    for (int i = 0; i < b.n_links; ++i) {
        if (state[static_cast<size_t>(i)] != 's') continue;
        for (int j = 0; j < b.n_links; ++j)
            if (j != i && is_green(state[static_cast<size_t>(j)]) && link_foes(b, i, j) && !link_yields(b, i, j)) {
                state[static_cast<size_t>(i)] = 'r';
                break;
            }
    }
}

// The state of every link while stage `s` is green.
std::string stage_state(const SiteBuild& b, const Stage& s) {
    std::string state(static_cast<size_t>(b.n_links), 'r');
    for (int i = 0; i < b.n_links; ++i)
        state[static_cast<size_t>(i)] = green_state(b.plan[static_cast<size_t>(i)], s.phases, turn_on_red(b));
    if (b.requests) {
        yield_to_foes(b, state);
        drop_unseen_rtor(b, state);
    }
    return state;
}

// Two links green together that the junction cannot serve together: crossing throughs (SUMO
// would let them drive through each other), or links that each yield to the other (SUMO
// refuses the program: "mutual conflict"). The timing then does not fit this junction's
// geometry or mapping, and netconvert's program stays.
KeepReason find_conflict(const SiteBuild& b) {
    if (!b.requests) return std::nullopt;
    auto same_approach = [&](int i, int j) {
        auto x = b.links.find(i), y = b.links.find(j);
        return x != b.links.end() && y != b.links.end() && x->second->from == y->second->from;
    };
    for (size_t k = 0; k < b.stages.size(); ++k) {
        const std::string& st = b.states[k];
        for (int i = 0; i < b.n_links; ++i) {
            if (!is_green(st[static_cast<size_t>(i)])) continue;
            for (int j = i + 1; j < b.n_links; ++j) {
                if (!is_green(st[static_cast<size_t>(j)])) continue;
                // Through lanes of one approach that merge behind the junction are foes
                // too, but the one that yields is 'g' (above): they do not cross.
                bool crossing = b.plan[static_cast<size_t>(i)].through && b.plan[static_cast<size_t>(j)].through &&
                                link_foes(b, i, j) && !same_approach(i, j);
                bool mutual = link_yields(b, i, j) && link_yields(b, j, i);
                if (crossing || mutual)
                    return "phase " + b.stages[k].name + " gives links " + std::to_string(i) + " and " +
                           std::to_string(j) + " green together, which the junction cannot serve (" +
                           (crossing ? "crossing through movements" : "each must yield to the other") + ")";
            }
        }
    }
    return std::nullopt;
}

// The green phase of stage `s`; `slack` is the time the actuated stages can give back by
// gapping out, which an actuated-coordinated controller hands to the coordinated phases.
ProgramPhase green_phase(const Stage& s, const std::string& state, double slack) {
    ProgramPhase green;
    green.duration = s.green;
    if (s.fixed) {
        green.min_duration = green.max_duration = s.green;
    } else if (s.coordinated) {
        green.min_duration = s.green;
        green.max_duration = s.green + slack;
    } else {
        green.min_duration = std::min(s.min_green, s.green);
        green.max_duration = std::max(s.max_green, s.green);
    }
    green.state = state;
    green.name = s.name;
    green.nema = s.phases;
    return green;
}

// Phase sequence: each stage's green, then yellow and all-red steps towards the next stage,
// starting with the coordinated stage's green (Synchro's offset refers to it).
std::vector<ProgramPhase> phase_sequence(const SiteBuild& b) {
    double slack = 0;
    for (const auto& s : b.stages)
        if (!s.fixed && !s.coordinated) slack += s.green - std::min(s.min_green, s.green);
    std::vector<ProgramPhase> sequence;
    for (size_t i = 0; i < b.stages.size(); ++i) {
        const Stage& s = b.stages[i];
        const std::string& cur = b.states[i];
        const std::string& next = b.states[(i + 1) % b.stages.size()];
        sequence.push_back(green_phase(s, cur, slack));
        std::string yellow = cur, red = cur;
        for (size_t l = 0; l < cur.size(); ++l) {
            bool x = is_green(cur[l]), y = is_green(next[l]);
            if (x && y) {
                yellow[l] = red[l] = (cur[l] == 'g' || next[l] == 'g') ? 'g' : 'G';
            } else if (x) {
                yellow[l] = 'y';
                red[l] = 'r';
            }
        }
        if (s.yellow > 0) sequence.push_back({s.yellow, s.yellow, s.yellow, yellow, s.name + " yellow", {}});
        if (s.all_red > 0) sequence.push_back({s.all_red, s.all_red, s.all_red, red, s.name + " all-red", {}});
    }
    size_t first = 0;
    for (size_t i = 0, g = 0; i < sequence.size(); ++i) {
        if (!sequence[i].green()) continue;
        if (g++ == b.start) {
            first = i;
            break;
        }
    }
    std::rotate(sequence.begin(), sequence.begin() + static_cast<std::ptrdiff_t>(first), sequence.end());
    return sequence;
}

// Per phase, the links its own movements open; per link, what it is.
void assign_link_roles(const SiteBuild& b, TlProgram& program) {
    for (int i = 0; i < b.n_links; ++i) {
        const LinkPlan& link = b.plan[static_cast<size_t>(i)];
        LinkRole role;
        role.link_index = i;
        if (!link.own.empty()) {
            for (const LaneGroup* g : link.own) {
                role.movement += (role.movement.empty() ? "" : "/") + g->name();
                for (int p : g->protected_phases) program.phase_links[p].insert(i);
                for (int p : g->permitted_phases) program.phase_links[p].insert(i);
            }
        } else if (link.followed) {
            role.movement = link.follow_name;
            role.follows = true;
        }
        program.links.push_back(role);
    }
}

// Vehicle extension: SUMO's gap on each lane is the VehExt of the phases serving it, plus the
// detector occupancy (BuildOptions::gap_occupancy).
void add_max_gaps(const SiteBuild& b, TlProgram& program) {
    std::map<std::string, double> gaps;
    for (int i = 0; i < b.n_links; ++i) {
        const LinkPlan& link = b.plan[static_cast<size_t>(i)];
        if (link.lane.empty()) continue;
        for (const LaneGroup* g : link.own) {
            for (const auto* list : {&g->protected_phases, &g->permitted_phases})
                for (int p : *list) {
                    double ext = b.in->phases.at(p).vehicle_extension;
                    auto [it, fresh] = gaps.emplace(link.lane, ext);
                    if (!fresh) it->second = std::max(it->second, ext);
                }
        }
    }
    for (const auto& [lane, gap] : gaps)
        program.params.push_back({"max-gap:" + lane, format_seconds(gap + b.options.gap_occupancy)});
}

// The site's program from its timing, or why netconvert's program stays.
KeepReason build_site_program(SiteBuild& b, const Timing& timing, const Classifier& classify,
                              const std::set<std::string>& programmed_tls, TlProgram& program) {
    if (auto keep = resolve_light(b, timing, programmed_tls)) return keep;
    if (auto keep = take_link_inventory(b)) return keep;
    if (auto keep = plan_movement_links(b, classify)) return keep;
    follow_uncovered_links(b);
    find_foe_relations(b);
    build_stages(b);
    keep_cycle(b);
    for (const auto& s : b.stages) b.states.push_back(stage_state(b, s));
    if (auto keep = find_conflict(b)) return keep;

    const TimingPlan& tp = b.in->plan;
    program.tl_id = b.tl;
    program.intersection = b.site.intersection;
    program.signal_id = b.signal_id;
    program.junction = b.site.junction;
    program.program_id = b.options.program_id;
    program.offset = tp.offset;
    program.cycle = tp.cycle;
    program.phases = phase_sequence(b);
    assign_link_roles(b, program);
    add_max_gaps(b, program);
    return std::nullopt;
}

}  // namespace

double TlProgram::total_duration() const {
    return std::accumulate(phases.begin(), phases.end(), 0.0,
                           [](double sum, const ProgramPhase& p) { return sum + p.duration; });
}

std::string timing_id(const sites::SiteJunction& site) {
    return site.signal_id.empty() ? site.intersection : site.signal_id;
}

ProgramSet build_programs(const net::Network& net, const std::vector<sites::SiteJunction>& sites, const Timing& timing,
                          const Classifier& classify, const BuildOptions& options) {
    ProgramSet set;
    if (!timing.files.empty()) set.source = timing.files.front().string();
    std::set<std::string> programmed_tls;
    for (const auto& site : sites) {
        SiteBuild b(net, site, options, set.warnings);
        TlProgram program;
        if (auto keep = build_site_program(b, timing, classify, programmed_tls, program)) {
            set.kept.push_back({site.intersection, site.junction, b.signal_id, *keep});
            set.warnings.push_back("signals: intersection " + site.intersection + " (junction " + site.junction +
                                   ", signal " + b.signal_id + ") keeps netconvert's program: " + *keep);
            continue;
        }
        programmed_tls.insert(b.tl);
        set.programs.push_back(std::move(program));
    }
    return set;
}

std::string to_xml(const ProgramSet& set) {
    std::string header = "Signal programs from " + set.made_from;
    if (!set.source.empty()) header += " (" + fs::path(set.source).filename().string() + ")";
    header +=
        ", written by Crossroads (lib/signals). Each tlLogic uses the net's tl id with a new\n"
        "     programID; loaded as an additional file it is the last program of its tl and so the\n"
        "     active one. Phase names give the NEMA phases that are green.";
    sumo::XmlWriter xml("additional", header);
    for (const auto& p : set.programs) {
        std::string links;
        for (const auto& l : p.links)
            links += " " + std::to_string(l.link_index) + "=" + (l.movement.empty() ? "-" : l.movement) +
                     (l.follows ? "*" : "");
        xml.add_comment("intersection " + p.intersection + ", signal " + p.signal_id + ", junction " + p.junction +
                        ": cycle " + format_seconds(p.cycle) + " s, offset " + format_seconds(p.offset) +
                        " s. Links:" + links + " (* follows that movement)");
        pugi::xml_node logic = xml.add(
            "tlLogic",
            {{"id", p.tl_id}, {"type", "actuated"}, {"programID", p.program_id}, {"offset", format_seconds(p.offset)}});
        for (const auto& [key, value] : p.params)
            sumo::append_element(logic, "param", {{"key", key}, {"value", value}});
        for (const auto& ph : p.phases)
            sumo::append_element(logic, "phase",
                                 {{"duration", format_seconds(ph.duration)},
                                  {"minDur", format_seconds(ph.min_duration)},
                                  {"maxDur", format_seconds(ph.max_duration)},
                                  {"state", ph.state},
                                  {"name", ph.name}});
    }
    return xml.text();
}

void write_tls(const ProgramSet& set, const fs::path& path) {
    write_file_atomic(path, to_xml(set));
}

}  // namespace crossroads::signals
