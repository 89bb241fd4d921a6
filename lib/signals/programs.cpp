#include "signals/programs.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "report/svg.hpp"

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
    std::vector<const LaneGroup*> own;     // lane groups of the movements the link carries
    const LaneGroup* followed = nullptr;   // the group it follows when it has none of its own
    std::string follow_name;               // the movement it stands for when following
    bool follow_fully = false;             // a right turn in the through's group takes its G too
    bool allow_rtor = false;               // Allow RTOR of its own column (right turns)
    char turn = 'T';
    bool through = false;
    std::string lane;                      // the incoming lane (for max-gap)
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
        if (serves(link.followed->protected_phases)) state = link.follow_fully ? 'G' : 'g';
        else if (serves(link.followed->permitted_phases)) state = 'g';
    }
    if (state == 'r' && rtor_option && link.turn == 'R') {
        bool rtor = link.allow_rtor ||
                    std::any_of(link.own.begin(), link.own.end(), [](const LaneGroup* g) { return g->allow_rtor; });
        if (rtor) state = 's';
    }
    return state;
}

bool is_green(char c) { return c == 'G' || c == 'g'; }

// The junction's own link order (incoming lanes in incLanes order, each lane's connections in
// file order). For a light of one junction netconvert numbers the tl links the same way; only
// then are the junction's <request> foes valid for tl link indices.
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
            if (c->tl != tl) return std::nullopt;
            out[c->link_index] = k++;
        }
    }
    for (auto [link, req] : out)
        if (link != req) return std::nullopt;
    return out;
}


} // namespace

double TlProgram::total_duration() const {
    return std::accumulate(phases.begin(), phases.end(), 0.0,
                           [](double sum, const ProgramPhase& p) { return sum + p.duration; });
}

std::string timing_id(const movements::SiteJunction& site) {
    return site.signal_id.empty() ? site.intersection : site.signal_id;
}

ProgramSet build_programs(const net::Network& net, const std::vector<movements::SiteJunction>& sites,
                          const Timing& timing, const Classifier& classify, const BuildOptions& options) {
    ProgramSet set;
    if (!timing.files.empty()) set.source = timing.files.front().string();
    std::set<std::string> programmed_tls;
    for (const auto& site : sites) {
        const std::string signal_id = timing_id(site);
        auto keep = [&](const std::string& reason) {
            set.kept.push_back({site.intersection, site.junction, signal_id, reason});
            set.warnings.push_back("signals: intersection " + site.intersection + " (junction " + site.junction +
                                   ", signal " + signal_id + ") keeps netconvert's program: " + reason);
        };
        const Intersection* in = timing.find(signal_id);
        if (!in) {
            keep("the timing file has no INTID '" + signal_id + "'");
            continue;
        }
        std::set<std::string> group{site.junction};
        group.insert(site.extra_junctions.begin(), site.extra_junctions.end());
        std::set<std::string> tls;
        bool missing = false;
        for (const auto& id : group) {
            const net::Junction* j = net.find_junction(id);
            if (!j) {
                keep("junction " + id + " is not in the network");
                missing = true;
                break;
            }
            for (const auto& e : j->incoming_edges)
                for (const net::Connection* c : net.connections_from(e))
                    if (!c->tl.empty()) tls.insert(c->tl);
        }
        if (missing) continue;
        if (tls.empty()) {
            keep("no traffic light controls the junction in the network (it is not signalised there)");
            continue;
        }
        if (tls.size() > 1) {
            std::string names;
            for (const auto& t : tls) names += (names.empty() ? "" : ", ") + t;
            keep("its links belong to several traffic lights (" + names + ")");
            continue;
        }
        const std::string tl = *tls.begin();
        if (programmed_tls.count(tl)) {
            keep("traffic light " + tl + " already got a program from another site");
            continue;
        }

        // Every link of the light, and whether it lies inside the site.
        int n_links = 0;
        std::map<int, const net::Connection*> links;
        std::set<std::string> outside;
        for (const auto& c : net.connections()) {
            if (c.tl != tl || c.link_index < 0) continue;
            n_links = std::max(n_links, c.link_index + 1);
            const net::Edge* from = net.find_edge(c.from);
            if (from && from->function == net::EdgeFunction::normal && !group.count(from->to)) outside.insert(from->to);
            if (!links.count(c.link_index)) links[c.link_index] = &c;
        }
        for (const auto& logic : net.tl_logics())
            if (logic.id == tl && !logic.phases.empty())
                n_links = std::max(n_links, static_cast<int>(logic.phases.front().state.size()));
        if (!outside.empty()) {
            std::string names;
            for (const auto& o : outside) names += (names.empty() ? "" : ", ") + o;
            keep("traffic light " + tl + " also controls junction(s) " + names + " outside the site");
            continue;
        }

        // Movements of the site (the counts' mapping) and the tl links each one uses: the
        // connections from its from edge to its to edge, through further junctions of the
        // site where the movement crosses several.
        std::vector<movements::MappedMovement> moves = classify(net, site);
        std::vector<LinkPlan> plan(static_cast<size_t>(n_links));
        std::vector<bool> covered(static_cast<size_t>(n_links), false);
        for (auto [index, c] : links) plan[static_cast<size_t>(index)].lane = c->from + "_" + std::to_string(c->from_lane);
        std::map<std::string, std::string> approach_of_edge;
        std::set<std::string> matched_groups;
        std::vector<std::string> untimed;
        int timed_links = 0;
        for (const auto& m : moves) {
            approach_of_edge.emplace(m.from_edge, m.approach);
            // Only the shortest paths count (fewest connections, as classify_site finds them),
            // so a detour through a neighbouring junction of the group adds no links.
            std::set<int> indices;
            size_t shortest = 0;
            std::vector<const net::Connection*> path;
            std::set<std::string> visited{m.from_edge};
            std::function<void(const std::string&)> walk = [&](const std::string& edge) {
                if (path.size() >= 4 || (shortest && path.size() + 1 > shortest)) return;
                for (const net::Connection* c : net.connections_from(edge)) {
                    if (visited.count(c->to)) continue;
                    path.push_back(c);
                    if (c->to == m.to_edge) {
                        if (!shortest || path.size() < shortest) {
                            shortest = path.size();
                            indices.clear();
                        }
                        for (const net::Connection* p : path)
                            if (p->tl == tl && p->link_index >= 0) indices.insert(p->link_index);
                    } else {
                        const net::Edge* next = net.find_edge(c->to);
                        if (next && group.count(next->to)) {
                            visited.insert(c->to);
                            walk(c->to);
                            visited.erase(c->to);
                        }
                    }
                    path.pop_back();
                }
            };
            walk(m.from_edge);
            const LaneGroup* own = in->find_group(m.approach, m.movement);
            const LaneGroup* followed = nullptr;
            std::string follow_name;
            if (!own) {
                // A movement the timing does not list: a U-turn goes with its approach's left,
                // anything else with the through, yielding.
                if (m.movement == 'U') followed = in->find_group(m.approach, 'L');
                if (!followed) followed = in->find_group(m.approach, 'T');
                if (followed) follow_name = followed->name();
                if (!indices.empty())
                    untimed.push_back(m.approach + std::string(1, m.movement) +
                                      (followed ? " follows " + followed->name() : " stays red"));
            } else {
                matched_groups.insert(own->name());
            }
            for (int i : indices) {
                LinkPlan& link = plan[static_cast<size_t>(i)];
                covered[static_cast<size_t>(i)] = true;
                link.turn = m.movement;
                link.through = link.through || m.movement == 'T';
                if (own) {
                    if (std::find(link.own.begin(), link.own.end(), own) == link.own.end()) link.own.push_back(own);
                    ++timed_links;
                } else if (followed && !link.followed) {
                    link.followed = followed;
                    link.follow_name = follow_name;
                    // Synchro writes a right turn that shares the through lanes with no phase of
                    // its own: it runs with the through group, protected when that is.
                    link.follow_fully = m.movement == 'R' && followed->turn == 'T';
                }
                if (m.movement == 'R') {
                    auto rtor = in->allow_rtor.find(m.approach + "R");
                    if (rtor != in->allow_rtor.end()) link.allow_rtor = link.allow_rtor || rtor->second;
                }
            }
        }
        if (matched_groups.empty() || timed_links == 0) {
            keep("no movement of the timing (" + std::to_string(in->lane_groups.size()) +
                 " lane groups) matches a signalised movement of the junction");
            continue;
        }
        for (const auto& g : in->lane_groups)
            if (!matched_groups.count(g.name()))
                set.warnings.push_back("signals: intersection " + site.intersection + " (signal " + signal_id +
                                       "): lane group " + g.name() + " has no movement in the network; left out");
        if (!untimed.empty()) {
            std::string list;
            for (const auto& u : untimed) list += (list.empty() ? "" : "; ") + u;
            set.warnings.push_back("signals: intersection " + site.intersection + ": movements without timing: " + list);
        }
        // Links no movement covers (e.g. pedestrian crossings, lanes the mapping left out).
        std::vector<int> red_links;
        for (int i = 0; i < n_links; ++i) {
            if (covered[static_cast<size_t>(i)]) continue;
            LinkPlan& link = plan[static_cast<size_t>(i)];
            auto c = links.find(i);
            const LaneGroup* followed = nullptr;
            if (c != links.end()) {
                auto approach = approach_of_edge.find(c->second->from);
                if (approach != approach_of_edge.end()) followed = in->find_group(approach->second, 'T');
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
            set.warnings.push_back("signals: intersection " + site.intersection + ": tl " + tl + " links " +
                                   join(red_links, ",") + " belong to no timed movement and stay red");

        // Foe relations for the 'G' check, where the light controls one junction (a site may
        // hold more, unsignalised or on other lights) and that junction's link order is the tl's.
        std::set<std::string> controlled;
        for (const auto& [index, c] : links)
            if (const net::Edge* from = net.find_edge(c->from)) controlled.insert(from->to);
        const net::Junction* single = controlled.size() == 1 ? net.find_junction(*controlled.begin()) : nullptr;
        std::optional<std::map<int, int>> requests;
        if (single) requests = request_index(net, *single, tl);

        // Stages per barrier (the flattening documented in programs.hpp).
        const TimingPlan& tp = in->plan;
        std::set<int> used_set;
        for (int p : in->used_phases()) used_set.insert(p);
        std::map<int, std::map<int, std::vector<int>>> rings;  // barrier -> ring -> phases by position
        for (int p : used_set) {
            const PhaseTiming& t = in->phases.at(p);
            rings[t.barrier][t.ring].push_back(p);
        }
        bool coordinated = tp.control_type == 3 && !tp.reference_phases.empty();
        bool pretimed = tp.control_type == 0;
        std::vector<Stage> stages;
        std::vector<std::string> notes;
        for (auto& [barrier, by_ring] : rings) {
            size_t k = 0;
            double length = 0;
            for (auto& [ring, list] : by_ring) {
                std::sort(list.begin(), list.end(), [&](int a, int b) {
                    return in->phases.at(a).position < in->phases.at(b).position;
                });
                k = std::max(k, list.size());
                double sum = 0;
                for (int p : list) sum += in->phases.at(p).split();
                if (length > 0 && std::fabs(sum - length) > 0.05)
                    notes.push_back("barrier " + std::to_string(barrier) + " rings differ in length (" +
                                    format_seconds(length) + " s, " + format_seconds(sum) + " s); the longer is kept");
                length = std::max(length, sum);
            }
            std::vector<Stage> local(k);
            for (size_t i = 0; i < k; ++i)
                for (auto& [ring, list] : by_ring) local[i].phases.push_back(list[std::min(i, list.size() - 1)]);
            double used_time = 0;
            for (size_t i = 0; i < k; ++i) {
                Stage& s = local[i];
                std::vector<int> ending, starting;
                for (int p : s.phases) {
                    if (i + 1 == k || !contains(local[i + 1].phases, p)) ending.push_back(p);
                    if (i == 0 || !contains(local[i - 1].phases, p)) starting.push_back(p);
                }
                for (int p : ending) {
                    const PhaseTiming& t = in->phases.at(p);
                    s.yellow = std::max(s.yellow, t.yellow);
                    s.all_red = std::max(s.all_red, t.all_red);
                    if (i + 1 < k) s.green = std::max(s.green, t.max_green);
                }
                for (int p : starting) {
                    const PhaseTiming& t = in->phases.at(p);
                    // A phase that stays green into the next stage has time there too: its
                    // minimum does not hold this stage open.
                    if (!contains(ending, p)) continue;
                    double min = t.min_green;
                    if (t.recall == 3) min = std::max(min, t.walk + t.dont_walk);  // pedestrian recall
                    s.min_green = std::max(s.min_green, min);
                    s.max_green = std::max(s.max_green, t.max_green);
                    if (t.recall == 2) s.fixed = true;  // maximum recall
                }
                if (i + 1 == k) s.green = length - used_time - s.yellow - s.all_red;
                used_time += s.green + s.yellow + s.all_red;
                if (s.green < std::max(1.0, s.min_green)) {
                    notes.push_back("stage " + join(s.phases, "+") + " had " + format_seconds(s.green) +
                                    " s of green left in its barrier; it gets its minimum");
                    s.green = std::max(1.0, s.min_green);
                }
                if (pretimed) s.fixed = true;
                if (coordinated && std::any_of(s.phases.begin(), s.phases.end(),
                                               [&](int p) { return contains(tp.reference_phases, p); }))
                    s.coordinated = true;
                s.name = join(s.phases, "+");
            }
            stages.insert(stages.end(), local.begin(), local.end());
        }
        // Keep Synchro's cycle: a difference goes to the coordinated stage (or the last one).
        double total = 0;
        for (const auto& s : stages) total += s.green + s.yellow + s.all_red;
        size_t start = 0;
        for (size_t i = 0; i < stages.size(); ++i) {
            if (std::any_of(stages[i].phases.begin(), stages[i].phases.end(),
                            [&](int p) { return contains(tp.reference_phases, p); })) {
                start = i;
                break;
            }
        }
        if (std::fabs(total - tp.cycle) > 0.05) {
            bool has_reference = std::any_of(stages.begin(), stages.end(), [&](const Stage& s) {
                return std::any_of(s.phases.begin(), s.phases.end(), [&](int p) { return contains(tp.reference_phases, p); });
            });
            Stage& absorb = has_reference ? stages[start] : stages.back();
            double green = absorb.green + tp.cycle - total;
            notes.push_back("the splits add up to " + format_seconds(total) + " s, the cycle is " +
                            format_seconds(tp.cycle) + " s; stage " + absorb.name + " takes the difference");
            if (green >= std::max(1.0, absorb.min_green)) absorb.green = green;
        }
        for (const auto& n : notes)
            set.warnings.push_back("signals: intersection " + site.intersection + " (signal " + signal_id + "): " + n);

        // States: green stages, then yellow and all-red steps towards the next stage.
        auto stage_state = [&](const Stage& s) {
            std::string state(static_cast<size_t>(n_links), 'r');
            for (int i = 0; i < n_links; ++i)
                state[static_cast<size_t>(i)] = green_state(plan[static_cast<size_t>(i)], s.phases, options.right_turn_on_red);
            // A green turn that crosses a 'G' through stream yields, and so does every green link
            // that the junction's own logic makes yield to another 'G' link: two lanes that merge
            // into one exit lane behind the junction (with both 'G' SUMO lets them drive into each
            // other and brakes at 9 m/s^2 when it notices; netconvert's programs make one 'g').
            // That holds for a link of a lane that fans out over several exit lanes too: only
            // the link onto the shared exit lane yields, the lane's other links keep their 'G'
            // (a map's 2 lanes onto 3 as 0 -> 0 and 1, 1 -> 1 and 2 merge at exit lane 1; the
            // stop-bar lanes of lanes.hpp fan out onto exit lanes of their own and never yield).
            // This is the rule greens.hpp checks, so no program we write fails it.
            if (requests) {
                for (int i = 0; i < n_links; ++i) {
                    if (state[static_cast<size_t>(i)] != 'G') continue;
                    bool turn = !plan[static_cast<size_t>(i)].through;
                    for (int j = 0; j < n_links; ++j) {
                        if (j == i || state[static_cast<size_t>(j)] != 'G') continue;
                        bool crosses_through = turn && plan[static_cast<size_t>(j)].through && single->foes(i, j);
                        if (crosses_through || single->yields(i, j)) {
                            state[static_cast<size_t>(i)] = 'g';
                            break;
                        }
                    }
                }
            }
            // A right turn on red ('s') waits only for the foes its response row names, and those
            // rows come from netconvert's program: a foe it never shared a green with there (the
            // cross street's through, into the same exit) it would not see. No RTOR in that stage
            // (greens.hpp would refuse the program).
            if (requests)
                for (int i = 0; i < n_links; ++i) {
                    if (state[static_cast<size_t>(i)] != 's') continue;
                    for (int j = 0; j < n_links; ++j)
                        if (j != i && is_green(state[static_cast<size_t>(j)]) && single->foes(i, j) && !single->yields(i, j)) {
                            state[static_cast<size_t>(i)] = 'r';
                            break;
                        }
                }
            return state;
        };
        std::vector<std::string> states;
        for (const auto& s : stages) states.push_back(stage_state(s));
        auto same_approach = [&](int i, int j) {
            auto a = links.find(i), b = links.find(j);
            return a != links.end() && b != links.end() && a->second->from == b->second->from;
        };
        // Two links green together that the junction cannot serve together: crossing throughs
        // (SUMO would let them drive through each other), or links that each yield to the other
        // (SUMO refuses the program: "mutual conflict"). The timing then does not fit this
        // junction's geometry or mapping, and netconvert's program stays.
        std::string conflict;
        if (requests) {
            for (size_t k = 0; k < stages.size() && conflict.empty(); ++k) {
                const std::string& st = states[k];
                for (int i = 0; i < n_links && conflict.empty(); ++i) {
                    if (!is_green(st[static_cast<size_t>(i)])) continue;
                    for (int j = i + 1; j < n_links; ++j) {
                        if (!is_green(st[static_cast<size_t>(j)])) continue;
                        // Through lanes of one approach that merge behind the junction are foes
                        // too, but the one that yields is 'g' (above): they do not cross.
                        bool crossing = plan[static_cast<size_t>(i)].through && plan[static_cast<size_t>(j)].through &&
                                        single->foes(i, j) && !same_approach(i, j);
                        bool mutual = single->yields(i, j) && single->yields(j, i);
                        if (crossing || mutual) {
                            conflict = "phase " + stages[k].name + " gives links " + std::to_string(i) + " and " +
                                       std::to_string(j) + " green together, which the junction cannot serve (" +
                                       (crossing ? "crossing through movements" : "each must yield to the other") +
                                       ")";
                            break;
                        }
                    }
                }
            }
        }
        if (!conflict.empty()) {
            keep(conflict);
            continue;
        }

        TlProgram program;
        program.tl_id = tl;
        program.intersection = site.intersection;
        program.signal_id = signal_id;
        program.junction = site.junction;
        program.program_id = options.program_id;
        program.offset = tp.offset;
        program.cycle = tp.cycle;
        // The time the actuated stages can give back by gapping out: an actuated-coordinated
        // controller hands it to the coordinated phases, so they may run that much longer.
        double slack = 0;
        for (const auto& s : stages)
            if (!s.fixed && !s.coordinated) slack += s.green - std::min(s.min_green, s.green);
        std::vector<ProgramPhase> sequence;
        for (size_t i = 0; i < stages.size(); ++i) {
            const Stage& s = stages[i];
            const std::string& cur = states[i];
            const std::string& next = states[(i + 1) % stages.size()];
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
            green.state = cur;
            green.name = s.name;
            green.nema = s.phases;
            sequence.push_back(green);
            std::string yellow = cur, red = cur;
            for (size_t l = 0; l < cur.size(); ++l) {
                bool a = is_green(cur[l]), b = is_green(next[l]);
                if (a && b) {
                    yellow[l] = red[l] = (cur[l] == 'g' || next[l] == 'g') ? 'g' : 'G';
                } else if (a) {
                    yellow[l] = 'y';
                    red[l] = 'r';
                }
            }
            if (s.yellow > 0) sequence.push_back({s.yellow, s.yellow, s.yellow, yellow, s.name + " yellow", {}});
            if (s.all_red > 0) sequence.push_back({s.all_red, s.all_red, s.all_red, red, s.name + " all-red", {}});
        }
        // Start with the coordinated stage's green: Synchro's offset refers to it.
        size_t first = 0;
        for (size_t i = 0, g = 0; i < sequence.size(); ++i) {
            if (!sequence[i].green()) continue;
            if (g++ == start) {
                first = i;
                break;
            }
        }
        std::rotate(sequence.begin(), sequence.begin() + static_cast<std::ptrdiff_t>(first), sequence.end());
        program.phases = std::move(sequence);

        // Per phase, the links its own movements open; per link, what it is.
        for (int i = 0; i < n_links; ++i) {
            const LinkPlan& link = plan[static_cast<size_t>(i)];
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
        // Vehicle extension: SUMO's gap on each lane is the VehExt of the phases serving it, plus
        // the detector occupancy (BuildOptions::gap_occupancy).
        std::map<std::string, double> gaps;
        for (int i = 0; i < n_links; ++i) {
            const LinkPlan& link = plan[static_cast<size_t>(i)];
            if (link.lane.empty()) continue;
            for (const LaneGroup* g : link.own) {
                for (const auto* list : {&g->protected_phases, &g->permitted_phases})
                    for (int p : *list) {
                        double ext = in->phases.at(p).vehicle_extension;
                        auto [it, fresh] = gaps.emplace(link.lane, ext);
                        if (!fresh) it->second = std::max(it->second, ext);
                    }
            }
        }
        for (const auto& [lane, gap] : gaps)
            program.params.push_back({"max-gap:" + lane, format_seconds(gap + options.gap_occupancy)});
        programmed_tls.insert(tl);
        set.programs.push_back(std::move(program));
    }
    return set;
}

std::string to_xml(const ProgramSet& set) {
    using report::xml_escape;
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<!-- Signal programs from " << report::xml_escape(set.made_from);
    if (!set.source.empty()) out << " (" << xml_escape(fs::path(set.source).filename().string()) << ")";
    out << ", written by Crossroads (lib/signals). Each tlLogic uses the net's tl id with a new\n"
           "     programID; loaded as an additional file it is the last program of its tl and so the\n"
           "     active one. Phase names give the NEMA phases that are green. -->\n";
    out << "<additional>\n";
    for (const auto& p : set.programs) {
        out << "    <!-- intersection " << xml_escape(p.intersection) << ", signal " << xml_escape(p.signal_id)
            << ", junction " << xml_escape(p.junction) << ": cycle " << format_seconds(p.cycle) << " s, offset "
            << format_seconds(p.offset) << " s. Links:";
        for (const auto& l : p.links)
            out << " " << l.link_index << "=" << (l.movement.empty() ? "-" : xml_escape(l.movement)) << (l.follows ? "*" : "");
        out << " (* follows that movement) -->\n";
        out << "    <tlLogic id=\"" << xml_escape(p.tl_id) << "\" type=\"actuated\" programID=\""
            << xml_escape(p.program_id) << "\" offset=\"" << format_seconds(p.offset) << "\">\n";
        for (const auto& [key, value] : p.params)
            out << "        <param key=\"" << xml_escape(key) << "\" value=\"" << xml_escape(value) << "\"/>\n";
        for (const auto& ph : p.phases) {
            out << "        <phase duration=\"" << format_seconds(ph.duration) << "\" minDur=\""
                << format_seconds(ph.min_duration) << "\" maxDur=\"" << format_seconds(ph.max_duration)
                << "\" state=\"" << ph.state << "\" name=\"" << xml_escape(ph.name) << "\"/>\n";
        }
        out << "    </tlLogic>\n";
    }
    out << "</additional>\n";
    return out.str();
}

void write_tls(const ProgramSet& set, const fs::path& path) { write_file_atomic(path, to_xml(set)); }

} // namespace crossroads::signals
