#include "signals/lanes.hpp"

#include "core/output.hpp"
#include "signals/resplit.hpp"
#include "sumo/tools.hpp"
#include "sumo/xml.hpp"

#include <unistd.h>
#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

namespace crossroads::signals {
namespace fs = std::filesystem;

std::string approach_edge(const std::vector<const movements::MappedMovement*>& moves) {
    for (char turn : {'T', 'L', 'R', 'U'})
        for (const auto* m : moves)
            if (m->movement == turn) return m->from_edge;
    return moves.front()->from_edge;
}

char movement_of(const net::Connection& c) {
    auto turn = net::turn_from_dir(c.dir);
    return turn ? net::turn_letter(*turn) : 'T';
}

std::vector<const net::Connection*> car_connections_from(const net::Network& net, const std::string& edge) {
    const net::Edge* e = net.find_edge(edge);
    int kerb = e ? e->kerb_lanes_without_cars() : 0;
    std::vector<const net::Connection*> out;
    for (const auto* c : net.connections_from(edge))
        if (c->from_lane >= kerb) out.push_back(c);
    return out;
}

namespace {

std::vector<int> range(int from, int to) {
    std::vector<int> out;
    for (int i = from; i < to; ++i) out.push_back(i);
    return out;
}

// Synchro's lane groups laid out from the right, beginning after `kerb` lanes that cars may not
// use: right-turn lanes, through lanes, left lanes.
std::map<char, std::vector<int>> lay_out(int left, int through, int right, int shared, int kerb = 0) {
    int n = kerb + left + through + right;
    std::vector<int> R = range(kerb, kerb + right), T = range(kerb + right, kerb + right + through),
                     L = range(kerb + right + through, n);
    std::map<char, std::vector<int>> lanes{{'R', R}, {'T', T}, {'L', L}, {'U', {n - 1}}};
    if (!T.empty() && ((shared & 2) || R.empty())) lanes['R'].push_back(T.front());
    if (!T.empty() && ((shared & 1) || L.empty())) lanes['L'].push_back(T.back());
    if (lanes['R'].empty()) lanes['R'] = {kerb};
    if (lanes['L'].empty()) lanes['L'] = {n - 1};
    if (T.empty()) {
        // No through lane group: a through movement shares the turn lanes next to the middle.
        if (!R.empty()) lanes['T'].push_back(R.back());
        if (!L.empty()) lanes['T'].push_back(L.front());
    }
    for (auto& [turn, list] : lanes) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    return lanes;
}

struct LaneLink {
    std::string from;
    std::string to;
    int from_lane;
    int to_lane;
    bool operator<(const LaneLink& o) const {
        return std::tie(from, to, from_lane, to_lane) < std::tie(o.from, o.to, o.from_lane, o.to_lane);
    }
};

// The lane-to-lane links of one movement: `from` lanes (sorted, rightmost first) onto an exit
// edge of `exit_lanes` lanes. Spread: the lanes spread evenly over the exit's lanes (fanning
// out onto a wider exit, merging onto a narrower one), as through lanes do and as every
// movement does onto a widened approach (vehicles cannot change lanes on it in time for their
// next turn). Otherwise turns keep to their side: left onto the exit's left lanes, right onto
// its right lanes.
//
// Through a signalised junction (`signalised`) two lanes must not share an exit lane where there
// are enough: both links are 'G' and cannot yield to each other, so SUMO lets the two streams
// meet inside the junction and brakes at 9 m/s^2 (0414 eastbound, 2 onto 5 with exit lane 2 from
// both: two dozen emergency brakes a run and the teleports of colliding followers). There the
// exit lanes are cut into one block per lane (split_lanes). At an unsignalised junction the
// junction's own right of way settles a shared exit lane, and the overlap leaves vehicles the
// choice.
//
// `goes_on[t]`: whether exit lane t goes straight on at the exit's end (empty: not known).
std::vector<std::pair<int, int>> lane_links(char movement, const std::vector<int>& from, int exit_lanes, bool spread,
                                            bool signalised, const std::vector<bool>& goes_on) {
    std::vector<std::pair<int, int>> out;
    int k = static_cast<int>(from.size());
    if ((movement == 'T' || spread) && signalised && exit_lanes >= k) {
        std::vector<int> first = split_lanes(k, exit_lanes, goes_on);
        for (int i = 0; i < k; ++i)
            for (int to = first[static_cast<size_t>(i)]; to < first[static_cast<size_t>(i) + 1]; ++to)
                out.emplace_back(from[static_cast<size_t>(i)], to);
        return out;
    }
    if (movement == 'T' || spread) {
        // Lane i covers the exit lanes under its share [i, i + 1) * exit_lanes / k of the width,
        // so 3 lanes onto 2 give 0 -> 0, 1 -> 0 and 1, 2 -> 1: no exit lane takes two lanes
        // that have no other way, and vehicles pick the freer lane where there is a choice.
        for (int i = 0; i < k; ++i) {
            int first = i * exit_lanes / k, last = ((i + 1) * exit_lanes + k - 1) / k - 1;
            for (int to = first; to <= std::max(first, last); ++to) out.emplace_back(from[static_cast<size_t>(i)], to);
        }
        return out;
    }
    for (int i = 0; i < k; ++i) {
        int to = movement == 'R' ? std::min(i, exit_lanes - 1) : std::max(0, exit_lanes - k + i);
        out.emplace_back(from[static_cast<size_t>(i)], to);
    }
    return out;
}

}  // namespace

std::vector<int> split_lanes(int lanes, int exit_lanes, const std::vector<bool>& goes_on) {
    // Equal shares: block i starts at the first exit lane whose centre lies in lane i's share.
    std::vector<int> centre(static_cast<size_t>(lanes) + 1, exit_lanes);
    centre[0] = 0;
    for (int i = 1; i < lanes; ++i) {
        int t = 0;
        while ((2 * t + 1) * lanes / (2 * exit_lanes) < i) ++t;
        centre[static_cast<size_t>(i)] = t;
    }
    std::vector<int> best = centre, cut(static_cast<size_t>(lanes) + 1);
    int best_served = -1, best_distance = 0;
    cut[0] = 0;
    cut[static_cast<size_t>(lanes)] = exit_lanes;
    // Every cut: first[1] < ... < first[lanes - 1], each block at least one lane.
    std::function<void(int)> walk = [&](int i) {
        if (i == lanes) {
            int served = 0, distance = 0;
            for (int b = 0; b < lanes; ++b) {
                bool any = goes_on.empty();
                for (int t = cut[static_cast<size_t>(b)]; t < cut[static_cast<size_t>(b) + 1] && !any; ++t)
                    any = goes_on[static_cast<size_t>(t)];
                served += any;
                distance += std::abs(cut[static_cast<size_t>(b)] - centre[static_cast<size_t>(b)]);
            }
            if (served > best_served || (served == best_served && distance < best_distance)) {
                best_served = served;
                best_distance = distance;
                best = cut;
            }
            return;
        }
        for (int t = cut[static_cast<size_t>(i) - 1] + 1; t <= exit_lanes - (lanes - i); ++t) {
            cut[static_cast<size_t>(i)] = t;
            walk(i + 1);
        }
    };
    walk(1);
    return best;
}

namespace {

// One approach of a site widened to the timing's lane counts, or nothing where the timing
// says nothing about its lanes or the map already has them.
std::optional<WidenedApproach> widen_approach(const net::Network& net, const sites::SiteJunction& site,
                                              const Intersection& in, const std::string& approach,
                                              const std::vector<const movements::MappedMovement*>& list) {
    auto count = [&](char turn) -> const LaneCount* {
        auto it = in.lane_counts.find(approach + turn);
        return it == in.lane_counts.end() ? nullptr : &it->second;
    };
    const LaneCount *l = count('L'), *t = count('T'), *r = count('R');
    if (!l && !t && !r) return std::nullopt;  // the timing says nothing about this approach's lanes
    std::string edge_id = approach_edge(list);
    const net::Edge* edge = net.find_edge(edge_id);
    if (!edge) return std::nullopt;
    // A turn leaving from an edge of its own (a channelised right) keeps that edge.
    auto on_edge = [&](char turn) {
        return std::any_of(list.begin(), list.end(),
                           [&](const auto* m) { return m->movement == turn && m->from_edge == edge_id; });
    };
    WidenedApproach w;
    w.intersection = site.intersection;
    w.signal_id = timing_id(site);
    w.approach = approach;
    w.edge = edge_id;
    w.left = l && on_edge('L') ? l->lanes : 0;
    w.through = t ? t->lanes : 0;
    w.right = r && on_edge('R') ? r->lanes : 0;
    w.lanes_before = static_cast<int>(edge->lanes.size());
    w.kerb_lanes = edge->kerb_lanes_without_cars();
    w.lanes_after = w.kerb_lanes + w.left + w.through + w.right;
    w.origin = t ? t->origin : l ? l->origin : r->origin;
    if (w.lanes_after < w.lanes_before) return std::nullopt;
    w.lanes_of = lay_out(w.left, w.through, w.right, t ? t->shared : 0, w.kerb_lanes);
    if (w.lanes_after == w.lanes_before) {
        // As many lanes as the map: laid out anew only where the timing gives a turn or
        // the through more lanes than the map's connections do.
        std::map<char, std::set<int>> mapped;
        for (const auto* c : car_connections_from(net, edge_id)) mapped[movement_of(*c)].insert(c->from_lane);
        bool short_of_lanes = false;
        for (char turn : {'L', 'T', 'R'}) {
            auto mine = w.lanes_of.find(turn);
            if (mine != w.lanes_of.end() && mapped.count(turn) && mine->second.size() > mapped[turn].size())
                short_of_lanes = true;
        }
        if (!short_of_lanes) return std::nullopt;
        w.relaid = true;
    }
    return w;
}

// Exit stubs, after all approaches are known (an approach is never also a stub): a short exit
// with fewer lanes than a widened through, onto a road with room for them all.
std::vector<WidenedApproach> exit_stubs(const net::Network& net, const std::vector<WidenedApproach>& approaches) {
    std::set<std::string> approach_edges;
    for (const auto& w : approaches) approach_edges.insert(w.edge);
    std::vector<WidenedApproach> stubs;
    for (const auto& w : approaches) {
        if (w.through < 2) continue;
        std::set<std::string> exits;
        for (const auto* c : net.connections_from(w.edge))
            if (movement_of(*c) == 'T') exits.insert(c->to);
        for (const auto& exit_id : exits) {
            const net::Edge* exit = net.find_edge(exit_id);
            if (!exit || approach_edges.count(exit_id)) continue;
            const int kerb = exit->kerb_lanes_without_cars();
            if (exit->car_lanes() >= w.through) continue;
            if (exit->length() >= kExitStubLength) continue;
            int next_lanes = 0;
            for (const auto* c : net.connections_from(exit_id))
                if (movement_of(*c) == 'T')
                    if (const net::Edge* next = net.find_edge(c->to))
                        next_lanes = std::max(next_lanes, static_cast<int>(next->lanes.size()));
            if (next_lanes < w.through) continue;
            WidenedApproach stub;
            stub.intersection = w.intersection;
            stub.signal_id = w.signal_id;
            stub.approach = w.approach + " exit";
            stub.edge = exit_id;
            stub.exit_stub = true;
            stub.lanes_before = static_cast<int>(exit->lanes.size());
            stub.through = w.through;
            stub.kerb_lanes = kerb;
            stub.lanes_after = kerb + w.through;
            stub.lanes_of = lay_out(0, w.through, 0, 0, kerb);
            stub.origin = w.origin;
            stubs.push_back(std::move(stub));
            approach_edges.insert(exit_id);
        }
    }
    return stubs;
}

// What the steps of lane_patch share: the widened edges and the connections they replace.
struct Relinking {
    const net::Network& net;
    std::map<std::string, const WidenedApproach*> widened;  // by edge
    std::set<LaneLink> removed, added;

    int lanes_after(const std::string& edge) const {
        auto it = widened.find(edge);
        if (it != widened.end()) return it->second->lanes_after;
        const net::Edge* e = net.find_edge(edge);
        return e ? static_cast<int>(e->lanes.size()) : 1;
    }

    // The lanes at its kerb that cars may not use (a bus lane), which no car movement is linked to.
    int kerb_lanes(const std::string& edge) const {
        auto it = widened.find(edge);
        if (it != widened.end()) return it->second->kerb_lanes;
        const net::Edge* e = net.find_edge(edge);
        return e ? e->kerb_lanes_without_cars() : 0;
    }

    // Which lanes of an exit go straight on at its end: the layout of a widened exit, else the
    // map's connections (empty where none does).
    std::vector<bool> goes_on(const std::string& exit, int exit_lanes) const {
        std::vector<bool> out(static_cast<size_t>(exit_lanes), false);
        if (auto next = widened.find(exit); next != widened.end()) {
            if (auto t = next->second->lanes_of.find('T'); t != next->second->lanes_of.end())
                for (int lane : t->second) out[static_cast<size_t>(lane)] = true;
        } else {
            for (const auto* n : net.connections_from(exit))
                if (movement_of(*n) == 'T' && n->from_lane < exit_lanes) out[static_cast<size_t>(n->from_lane)] = true;
        }
        if (std::none_of(out.begin(), out.end(), [](bool b) { return b; })) out.clear();
        return out;
    }
};

// Out of the widened edge: each movement from its lanes onto the exit's car lanes (a kerb bus
// lane keeps its own links).
void relink_out_of(Relinking& r, const WidenedApproach& w) {
    for (const auto* c : r.net.connections_from(w.edge)) {
        if (c->from_lane < w.kerb_lanes) continue;
        r.removed.insert({c->from, c->to, c->from_lane, c->to_lane});
        char m = movement_of(*c);
        auto lanes = w.lanes_of.find(m);
        if (lanes == w.lanes_of.end() || lanes->second.empty()) continue;
        bool signalised = !c->tl.empty();
        int exit_kerb = r.kerb_lanes(c->to), exit_lanes = r.lanes_after(c->to);
        std::vector<bool> goes_on = signalised ? r.goes_on(c->to, exit_lanes) : std::vector<bool>{};
        if (!goes_on.empty()) goes_on.erase(goes_on.begin(), goes_on.begin() + exit_kerb);
        for (auto [from_lane, to_lane] :
             lane_links(m, lanes->second, exit_lanes - exit_kerb, r.widened.count(c->to) > 0, signalised, goes_on))
            r.added.insert({c->from, c->to, from_lane, to_lane + exit_kerb});
    }
}

// Into the widened edge, from edges that are not widened themselves (those connect from their
// lanes): each movement's lanes spread over all of its lanes.
void relink_into(Relinking& r, const WidenedApproach& w) {
    // Its lanes are the map's, or (storage) the new ones begin where the pocket does: the
    // connections into it stay.
    if (w.relaid || w.storage) return;
    std::map<std::pair<std::string, char>, std::set<int>> into;  // (from edge, movement) -> its lanes
    for (const auto& c : r.net.connections()) {
        if (c.to != w.edge || r.widened.count(c.from) || c.to_lane < w.kerb_lanes) continue;
        const net::Edge* from = r.net.find_edge(c.from);
        if (!from || from->is_internal()) continue;
        r.removed.insert({c.from, c.to, c.from_lane, c.to_lane});
        into[{c.from, movement_of(c)}].insert(c.from_lane);
    }
    for (auto& [key, lane_set] : into) {
        // A lane of the edge before that leads nowhere (OSM's extra lane ending at a lane
        // drop) continues straight on now that the widened edge has room for it.
        if (key.second == 'T') {
            std::set<int> connected;
            for (const auto* c : r.net.connections_from(key.first)) connected.insert(c->from_lane);
            int lanes = static_cast<int>(r.net.find_edge(key.first)->lanes.size());
            for (int lane = 0; lane < lanes; ++lane)
                if (!connected.count(lane) &&
                    r.net.find_edge(key.first)->lanes[static_cast<size_t>(lane)].allows_passenger())
                    lane_set.insert(lane);
        }
        for (auto [from_lane, to_lane] :
             lane_links(key.second, {lane_set.begin(), lane_set.end()}, w.lanes_after - w.kerb_lanes, true, false, {}))
            r.added.insert({key.first, w.edge, from_lane, to_lane + w.kerb_lanes});
    }
}

// The lane whose permissions the new lanes take: they are added on the left, so the leftmost
// lane that cars may use (a bus or bicycle lane at the kerb is no model for them).
const net::Lane& model_lane(const net::Edge& edge) {
    for (auto lane = edge.lanes.rbegin(); lane != edge.lanes.rend(); ++lane)
        if (lane->allows_passenger()) return *lane;
    return edge.lanes.back();
}

// The edge file: each widened edge's lane count; new lanes take the permissions of model_lane.
std::string widened_edges_xml(const net::Network& net, const LanePlan& plan) {
    sumo::XmlWriter edges("edges");
    for (const auto& w : plan.approaches) {
        pugi::xml_node edge = edges.add("edge", {{"id", w.edge}, {"numLanes", std::to_string(w.lanes_after)}});
        const net::Lane& model = model_lane(*net.find_edge(w.edge));
        for (int i = w.lanes_before; i < w.lanes_after; ++i) {
            pugi::xml_node lane = sumo::append_element(edge, "lane", {{"index", std::to_string(i)}});
            if (!model.allow.empty()) sumo::append_attributes(lane, {{"allow", model.allow}});
            if (!model.disallow.empty()) sumo::append_attributes(lane, {{"disallow", model.disallow}});
        }
    }
    return edges.text();
}

std::string connections_xml(const Relinking& r) {
    sumo::XmlWriter connections("connections");
    auto add = [&connections](const char* tag, const LaneLink& l) {
        connections.add(tag, {{"from", l.from},
                              {"to", l.to},
                              {"fromLane", std::to_string(l.from_lane)},
                              {"toLane", std::to_string(l.to_lane)}});
    };
    for (const auto& l : r.removed) add("delete", l);
    for (const auto& l : r.added) add("connection", l);
    return connections.text();
}

}  // namespace

LanePlan plan_stop_bar_lanes(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                             const Timing& timing, const Classifier& classify) {
    LanePlan plan;
    for (const auto& site : sites) {
        const Intersection* in = timing.find(timing_id(site));
        if (!in || in->lane_counts.empty()) continue;
        auto moves = classify(net, site);
        std::map<std::string, std::vector<const movements::MappedMovement*>> by_approach;
        for (const auto& m : moves) by_approach[m.approach].push_back(&m);
        for (const auto& [approach, list] : by_approach)
            if (auto w = widen_approach(net, site, *in, approach, list)) plan.approaches.push_back(std::move(*w));
    }
    std::vector<WidenedApproach> stubs = exit_stubs(net, plan.approaches);
    plan.approaches.insert(plan.approaches.end(), stubs.begin(), stubs.end());
    return plan;
}

namespace {

// Lanes each movement of the approach edge uses: the plan's layout where it widens the edge, else
// the map's connections.
std::map<char, size_t> lanes_per_movement(const net::Network& net, const std::string& edge,
                                          const WidenedApproach* widened) {
    std::map<char, size_t> out;  // L T R (a U-turn goes with the left)
    if (widened) {
        for (const auto& [turn, lanes] : widened->lanes_of)
            if (turn != 'U') out[turn] = lanes.size();
        return out;
    }
    std::map<char, std::set<int>> lanes;
    for (const auto* c : car_connections_from(net, edge)) lanes[movement_of(*c)].insert(c->from_lane);
    for (const auto& [turn, set] : lanes)
        if (turn != 'U') out[turn] = set.size();
    return out;
}

// The storage (m) one approach needs: twice a cycle's queue of its busiest lane (see lanes.hpp).
double needed_storage(const std::string& approach, const std::map<char, size_t>& lanes,
                      const std::map<std::string, double>& flows, double cycle) {
    auto flow = [&](char turn) { return volume_of(flows, approach + turn); };
    double per_lane = 0;  // veh/h
    for (char turn : {'L', 'T', 'R'}) {
        auto it = lanes.find(turn);
        if (it == lanes.end() || it->second == 0) continue;
        double volume = flow(turn) + (turn == 'L' ? flow('U') : 0.0);
        per_lane = std::max(per_lane, volume / static_cast<double>(it->second));
    }
    return 2.0 * per_lane * cycle / 3600.0 * kQueueSpacing;
}

// The edge that feeds `approach` straight on through an unsignalised node, with the most links
// into it; null where there is none or a signal is between them.
const net::Edge* straight_feeder(const net::Network& net, const net::Edge& approach) {
    const net::Junction* node = net.find_junction(approach.from);
    if (!node) return nullptr;
    const net::Edge* best = nullptr;
    size_t best_links = 0;
    for (const auto& id : node->incoming_edges) {
        const net::Edge* feeder = net.find_edge(id);
        if (!feeder || feeder->is_internal() || feeder->from == approach.to) continue;
        size_t links = 0;
        for (const auto* c : net.connections_from(id)) {
            if (c->to != approach.id) continue;
            if (!c->tl.empty()) return nullptr;
            if (movement_of(*c) == 'T') ++links;
        }
        if (links > best_links) best = feeder, best_links = links;
    }
    return best;
}

}  // namespace

std::vector<WidenedApproach> plan_pocket_storage(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                                 const Classifier& classify, const LanePlan& plan,
                                                 const std::map<std::string, std::map<std::string, double>>& volumes,
                                                 const std::map<std::string, double>& cycles) {
    std::map<std::string, const WidenedApproach*> widened;
    for (const auto& w : plan.approaches) widened[w.edge] = &w;
    std::map<std::string, std::vector<movements::MappedMovement>> moves_of;
    std::set<std::string> counted_edges;  // every counted approach edge: none is given another's lanes
    for (const auto& site : sites) {
        moves_of[site.intersection] = classify(net, site);
        for (const auto& m : moves_of[site.intersection]) counted_edges.insert(m.from_edge);
    }
    std::vector<WidenedApproach> out;
    std::set<std::string> extended;
    for (const auto& site : sites) {
        auto cycle = cycles.find(site.intersection);
        auto flows = volumes.find(site.intersection);
        if (cycle == cycles.end() || flows == volumes.end()) continue;
        std::map<std::string, std::vector<const movements::MappedMovement*>> by_approach;
        for (const auto& m : moves_of[site.intersection]) by_approach[m.approach].push_back(&m);
        for (const auto& [approach, list] : by_approach) {
            const net::Edge* edge = net.find_edge(approach_edge(list));
            if (!edge) continue;
            auto own = widened.find(edge->id);
            const WidenedApproach* layout = own == widened.end() ? nullptr : own->second;
            int lanes = layout ? layout->lanes_after : static_cast<int>(edge->lanes.size());
            double storage =
                needed_storage(approach, lanes_per_movement(net, edge->id, layout), flows->second, cycle->second);
            if (edge->length() >= storage) continue;
            const net::Edge* feeder = straight_feeder(net, *edge);
            if (!feeder || static_cast<int>(feeder->lanes.size()) >= lanes || feeder->length() > kMaxStorageFeeder ||
                counted_edges.count(feeder->id) || widened.count(feeder->id) || !extended.insert(feeder->id).second)
                continue;
            WidenedApproach w;
            w.intersection = site.intersection;
            w.signal_id = timing_id(site);
            w.approach = approach + " storage";
            w.edge = feeder->id;
            w.storage = true;
            w.lanes_before = static_cast<int>(feeder->lanes.size());
            w.kerb_lanes = feeder->kerb_lanes_without_cars();
            w.lanes_after = lanes;
            w.through = lanes - w.kerb_lanes;
            w.lanes_of = {
                {'T', range(w.kerb_lanes, lanes)}, {'R', {w.kerb_lanes}}, {'L', {lanes - 1}}, {'U', {lanes - 1}}};
            if (layout) w.origin = layout->origin;
            out.push_back(std::move(w));
        }
    }
    return out;
}

LanePatch lane_patch(const net::Network& net, const LanePlan& plan) {
    Relinking r{net, {}, {}, {}};
    for (const auto& w : plan.approaches) r.widened[w.edge] = &w;
    for (const auto& w : plan.approaches) {
        relink_out_of(r, w);
        relink_into(r, w);
    }
    LanePatch patch;
    patch.edges_xml = widened_edges_xml(net, plan);
    patch.connections_xml = connections_xml(r);
    return patch;
}

void rewrite_network(const fs::path& in_net, const std::vector<std::string>& options, const fs::path& out_net,
                     const std::vector<NetworkPatch>& patches) {
    const std::string pid = std::to_string(getpid());
    fs::path tmp_net = out_net.parent_path() / (".rewrite-" + pid + ".net.xml");
    std::vector<fs::path> files;
    auto clean = [&] {
        for (const auto& f : files) fs::remove(f);
    };
    std::vector<std::string> args{"--sumo-net-file", in_net.string()};
    args.insert(args.end(), options.begin(), options.end());
    try {
        for (const auto& patch : patches) {
            const char* suffix = patch.option == "--edge-files"   ? ".edg.xml"
                                 : patch.option == "--node-files" ? ".nod.xml"
                                                                  : ".con.xml";
            files.push_back(out_net.parent_path() / ("." + patch.name + "-" + pid + suffix));
            write_file_atomic(files.back(), patch.xml);
            args.insert(args.end(), {patch.option, files.back().string()});
        }
        for (const char* a : {"--output-file", "", "--output.original-names", "true", "--output.street-names", "true",
                              "--no-warnings", "true"})
            args.push_back(*a ? a : tmp_net.string());
        sumo::run_tool("netconvert", args);
        fs::rename(tmp_net, out_net);
    } catch (...) {
        fs::remove(tmp_net);
        clean();
        throw;
    }
    clean();
}

void apply_lane_plan(const net::Network& net, const LanePlan& plan, const fs::path& out_net) {
    LanePatch patch = lane_patch(net, plan);
    rewrite_network(
        net.path(), {}, out_net,
        {{"lanes", "--edge-files", patch.edges_xml}, {"lanes", "--connection-files", patch.connections_xml}});
}

}  // namespace crossroads::signals
