#include "demand/candidates.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "demand/graph.hpp"
#include "demand/site_index.hpp"
#include "sumo/tools.hpp"
#include "sumo/xml.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <unordered_map>

namespace crossroads::demand {
namespace fs = std::filesystem;

const char* endpoint_kind_name(EndpointKind kind) {
    switch (kind) {
        case EndpointKind::main_road:
            return "main_road";
        case EndpointKind::side_street:
            return "side_street";
        case EndpointKind::uncounted:
            return "uncounted";
    }
    return "?";
}

std::vector<std::unordered_set<std::string>> site_groups(const std::vector<sites::SiteJunction>& sites) {
    std::vector<std::unordered_set<std::string>> groups;
    for (const auto& s : sites) {
        std::unordered_set<std::string> g{s.junction};
        g.insert(s.extra_junctions.begin(), s.extra_junctions.end());
        groups.push_back(std::move(g));
    }
    return groups;
}

std::vector<MovementPath> movement_paths(const net::Network& net, const movements::MovementTable& table,
                                         const std::vector<sites::SiteJunction>& sites) {
    EdgeGraph graph(net);
    SiteIndex index(graph, table, sites);
    std::vector<std::unordered_set<std::string>> internal(index.groups.size());
    for (size_t i = 0; i < graph.size(); ++i)
        for (size_t s = 0; s < index.groups.size(); ++s)
            if (index.inside(s, graph.edge(i))) internal[s].insert(graph.id(i));
    std::vector<MovementPath> out;
    for (size_t r = 0; r < table.rows.size(); ++r) {
        MovementPath path;
        path.row = r;
        path.internal = internal[index.by_intersection.at(table.rows[r].intersection)];
        for (size_t e : index.paths[r]) path.edges.push_back(graph.id(e));
        out.push_back(std::move(path));
    }
    return out;
}

namespace {

// The depth-first walk of enumerate_routes: from each entry through the corridor's edges to
// an exit, crossing counted sites by counted movements only.
//
// A route's turning span is the run of counted sites from where it joins the main road (its
// side-street or driveway entry, or its first turn) to where it leaves it (its last turn or
// its exit): at most CandidateOptions::max_turn_span sites. Beyond that a route only goes on
// straight to the main road's end. Without the limit the routes between every pair of side
// streets grow with the square of the corridor's length; with it they grow linearly, and the
// whole-corridor main-road streams of the endpoint rule are all still there.
class RouteWalker {
public:
    RouteWalker(const net::Network& net, const movements::MovementTable& table,
                const std::vector<sites::SiteJunction>& sites, const Corridor& corridor,
                const CandidateOptions& options)
        : m_graph(net),
          m_index(m_graph, table, sites),
          m_options(options),
          m_allowed(m_graph.size(), 0),
          m_exit(m_graph.size(), 0),
          m_on_path(m_graph.size(), 0) {
        for (const auto& p : movement_paths(net, table, sites)) {
            if (p.edges.empty()) continue;
            Move m;
            for (const auto& e : p.edges) m.edges.push_back(*m_graph.index(e));
            m.through = table.rows[p.row].movement == 'T';
            m_moves[{m_index.by_intersection.at(table.rows[p.row].intersection), m.edges.front()}].push_back(m);
        }
        for (const auto& e : corridor.edges)
            if (auto i = m_graph.index(e)) m_allowed[*i] = 1;
        for (const auto& ep : corridor.endpoints)
            if (auto i = m_graph.index(ep.edge); i && !ep.entry)
                m_exit[*i] = ep.kind == EndpointKind::main_road ? kMainExit : kOtherExit;
        if (!options.driveway_left_turns) forbid_driveway_lefts(corridor);
    }

    std::vector<Route> walk_from(const std::vector<Endpoint>& endpoints) {
        for (const auto& ep : endpoints) {
            auto s = m_graph.index(ep.edge);
            if (!ep.entry || !s) continue;
            m_path = {*s};
            m_on_path[*s] = 1;
            walk(*s, 0, ep.kind == EndpointKind::main_road ? kNotJoined : 0);
            m_on_path[*s] = 0;
        }
        return std::move(m_routes);
    }

private:
    struct Move {
        std::vector<size_t> edges;
        bool through = false;
    };
    static constexpr int kNotJoined = -1;
    static constexpr char kMainExit = 1, kOtherExit = 2;

    // Left (and U-) turns out of and into driveways (CandidateOptions::driveway_left_turns).
    void forbid_driveway_lefts(const Corridor& corridor) {
        auto is_left = [](char dir) { return dir == 'l' || dir == 'L' || dir == 't'; };
        for (const auto& ep : corridor.endpoints) {
            if (ep.kind != EndpointKind::uncounted) continue;
            auto attach = m_graph.index(ep.attach_edge);
            if (!attach) continue;
            if (ep.entry) {
                for (size_t n : m_graph.successors(*attach))
                    if (is_left(m_graph.dir(*attach, n))) m_forbidden.insert({*attach, n});
            } else {
                for (size_t p : m_graph.predecessors(*attach))
                    if (is_left(m_graph.dir(p, *attach))) m_forbidden.insert({p, *attach});
            }
        }
    }

    void emit() {
        if (m_routes.size() >= m_options.max_routes)
            throw Error("more than " + std::to_string(m_options.max_routes) +
                        " candidate routes; name the main road with --main-road or shorten the corridor");
        Route r;
        r.id = "r" + std::to_string(m_routes.size());
        for (size_t x : m_path) r.edges.push_back(m_graph.id(x));
        m_routes.push_back(std::move(r));
    }

    // span: counted sites crossed since the route joined the main road, kNotJoined before.
    void walk(size_t e, int carried, int span) {
        if (m_exit[e]) {
            bool within = m_exit[e] == kMainExit || span <= static_cast<int>(m_options.max_turn_span);
            if (carried > 0 && within) emit();
            return;
        }
        if (auto site = m_index.of_junction(m_graph.edge(e).to)) {
            cross_site(*site, e, carried, span);
            return;
        }
        for (size_t n : m_graph.onward(e)) {
            if (!m_allowed[n] || m_on_path[n] || m_forbidden.count({e, n})) continue;
            m_path.push_back(n);
            m_on_path[n] = 1;
            walk(n, carried, span);
            m_on_path[n] = 0;
            m_path.pop_back();
        }
    }

    // Only counted movements cross a counted site.
    void cross_site(size_t site, size_t e, int carried, int span) {
        auto it = m_moves.find({site, e});
        if (it == m_moves.end()) return;
        for (const auto& m : it->second) {
            int next_span = span == kNotJoined ? (m.through ? kNotJoined : 1) : span + 1;
            if (!m.through && next_span > static_cast<int>(m_options.max_turn_span)) continue;
            bool loop = std::any_of(m.edges.begin() + 1, m.edges.end(), [&](size_t x) { return m_on_path[x] != 0; });
            if (loop) continue;
            for (auto x = m.edges.begin() + 1; x != m.edges.end(); ++x) {
                m_path.push_back(*x);
                m_on_path[*x] = 1;
            }
            walk(m.edges.back(), carried + 1, next_span);
            for (auto x = m.edges.begin() + 1; x != m.edges.end(); ++x) {
                m_on_path[*x] = 0;
                m_path.pop_back();
            }
        }
    }

    EdgeGraph m_graph;
    SiteIndex m_index;
    const CandidateOptions& m_options;
    std::map<std::pair<size_t, size_t>, std::vector<Move>> m_moves;  // per site and approach edge
    std::vector<char> m_allowed, m_exit, m_on_path;
    std::set<std::pair<size_t, size_t>> m_forbidden;
    std::vector<size_t> m_path;
    std::vector<Route> m_routes;
};

}  // namespace

std::vector<Route> enumerate_routes(const net::Network& net, const movements::MovementTable& table,
                                    const std::vector<sites::SiteJunction>& sites, const Corridor& corridor,
                                    const CandidateOptions& options) {
    return RouteWalker(net, table, sites, corridor, options).walk_from(corridor.endpoints);
}

std::vector<std::vector<size_t>> route_movements(const std::vector<Route>& routes,
                                                 const std::vector<MovementPath>& paths) {
    std::unordered_map<std::string, std::vector<const MovementPath*>> by_from;
    for (const auto& p : paths)
        if (!p.edges.empty()) by_from[p.edges.front()].push_back(&p);
    std::vector<std::vector<size_t>> out(routes.size());
    for (size_t r = 0; r < routes.size(); ++r) {
        const auto& edges = routes[r].edges;
        for (size_t i = 0; i + 1 < edges.size(); ++i) {
            auto it = by_from.find(edges[i]);
            if (it == by_from.end()) continue;
            for (const MovementPath* p : it->second) {
                const std::string& to = p->edges.back();
                size_t k = i + 1;
                while (k < edges.size() && edges[k] != to && p->internal.count(edges[k])) ++k;
                if (k < edges.size() && edges[k] == to) out[r].push_back(p->row);
            }
        }
        std::sort(out[r].begin(), out[r].end());
        out[r].erase(std::unique(out[r].begin(), out[r].end()), out[r].end());
    }
    return out;
}

namespace {

// Prefixes and suffixes that take a route to the network's fringe: shortest paths (by length)
// from any edge nothing leads into, and to any edge that leads nowhere, that cross no counted
// site (a way to the fringe through a counted intersection would make movements nobody meant).
struct FringePaths {
    ShortestPaths to_source;  // searched forward from the sources: path(e) is source ... e
    ShortestPaths to_sink;    // searched backward from the sinks: path(e) is e ... sink

    FringePaths(const EdgeGraph& g, const std::unordered_set<std::string>& blocked) {
        std::vector<size_t> sources, sinks;
        for (size_t i = 0; i < g.size(); ++i) {
            if (g.backward(i).empty()) sources.push_back(i);
            if (g.onward(i).empty()) sinks.push_back(i);
        }
        SearchOptions forward;
        forward.expand = [&](size_t x) { return !blocked.count(g.edge(x).to); };
        to_source = shortest_paths(g, sources, forward);
        SearchOptions backward;
        backward.backward = true;
        backward.expand = [&](size_t x) { return !blocked.count(g.edge(x).from); };
        to_sink = shortest_paths(g, sinks, backward);
    }
};

std::optional<std::vector<std::string>> extend_to_fringe(const EdgeGraph& g, const FringePaths& f,
                                                         const std::vector<std::string>& edges) {
    size_t first = *g.index(edges.front()), last = *g.index(edges.back());
    if (!f.to_source.reached(first) || !f.to_sink.reached(last)) return std::nullopt;
    std::vector<std::string> out;
    auto prefix = f.to_source.path(first), suffix = f.to_sink.path(last);
    for (size_t k = 0; k + 1 < prefix.size(); ++k) out.push_back(g.id(prefix[k]));
    out.insert(out.end(), edges.begin(), edges.end());
    for (size_t k = 1; k < suffix.size(); ++k) out.push_back(g.id(suffix[k]));
    std::unordered_set<std::string> seen;
    for (const auto& e : out)
        if (!seen.insert(e).second) return std::nullopt;  // the way to the fringe loops through the route
    return out;
}

// Items [from, to) of v, space-separated (a route's via edges).
std::string join(const std::vector<std::string>& v, size_t from, size_t to) {
    return crossroads::join(
        {v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to)}, " ");
}

// One duarouter call for all candidates: each route becomes a trip from its first to its last
// edge via every edge between, so duarouter either confirms exactly our path or reports it.
std::vector<Route> confirm_with_duarouter(const net::Network& net, const std::vector<Route>& routes,
                                          const fs::path& work_dir, std::vector<std::string>& rejected) {
    if (routes.empty()) return {};
    fs::create_directories(work_dir);
    fs::path trips = work_dir / "candidates.trips.xml";
    fs::path out = work_dir / "candidates.rou.xml";
    pugi::xml_document xml;
    pugi::xml_node root = xml.append_child("routes");
    for (const auto& r : routes) {
        pugi::xml_node trip = root.append_child("trip");
        trip.append_attribute("id") = r.id.c_str();
        trip.append_attribute("depart") = "0";
        trip.append_attribute("from") = r.edges.front().c_str();
        trip.append_attribute("to") = r.edges.back().c_str();
        if (r.edges.size() > 2) trip.append_attribute("via") = join(r.edges, 1, r.edges.size() - 1).c_str();
    }
    sumo::write_xml(xml, trips);
    auto run =
        sumo::run_tool("duarouter", {"-n", net.path().string(), "--route-files", trips.string(), "-o", out.string(),
                                     "--write-trips", "false", "--ignore-errors", "true", "--no-step-log", "true",
                                     "--alternatives-output", (work_dir / "candidates.alt.xml").string()});
    pugi::xml_document doc;
    if (!doc.load_file(out.c_str())) throw Error("duarouter wrote no readable route file: " + out.string());
    std::unordered_map<std::string, std::vector<std::string>> confirmed;
    for (auto v : doc.child("routes").children("vehicle")) {
        auto edges = split(v.child("route").attribute("edges").as_string(), ' ');
        edges.erase(std::remove(edges.begin(), edges.end(), std::string()), edges.end());
        confirmed[v.attribute("id").as_string()] = edges;
    }
    std::vector<Route> kept;
    for (const auto& r : routes) {
        auto it = confirmed.find(r.id);
        if (it == confirmed.end())
            rejected.push_back(r.id + ": duarouter could not route " + join(r.edges, 0, r.edges.size()));
        else if (it->second != r.edges)
            rejected.push_back(r.id + ": duarouter drives it differently (" + join(it->second, 0, it->second.size()) +
                               ")");
        else
            kept.push_back(r);
    }
    return kept;
}

}  // namespace

namespace {

// --endpoints boundary: every route extended to the network's fringe.
std::vector<Route> extend_all_to_fringe(const EdgeGraph& graph, const SiteIndex& index,
                                        const std::vector<Route>& routes, std::vector<std::string>& rejected) {
    std::unordered_set<std::string> blocked;
    for (const auto& g : index.groups) blocked.insert(g.begin(), g.end());
    FringePaths fringe(graph, blocked);
    std::set<std::vector<std::string>> seen;
    std::vector<Route> extended;
    for (const auto& r : routes) {
        auto edges = extend_to_fringe(graph, fringe, r.edges);
        if (!edges) {
            rejected.push_back(r.id + ": no loop-free way from/to the network's fringe");
            continue;
        }
        if (!seen.insert(*edges).second) continue;
        extended.push_back({"r" + std::to_string(extended.size()), std::move(*edges)});
    }
    return extended;
}

// Routes for the movements that no route of the endpoint rule makes (a net whose corridor
// has a gap, a movement whose approach only a far side street reaches), one per movement:
// from its approach back to the nearest corridor entry and from its exit on to the nearest
// corridor exit; failing that to the network's fringe; failing that by any drivable path.
// The first two tiers cross other counted sites only by counted movements, so the fit sees
// every count the route adds.
class MovementFallbacks {
public:
    MovementFallbacks(const EdgeGraph& graph, const SiteIndex& index, const CandidateSet& set, bool paper)
        : m_graph(graph),
          m_index(index),
          m_targets_entry(graph.size(), 0),
          m_targets_exit(graph.size(), 0),
          m_fringe_entry(graph.size(), 0),
          m_fringe_exit(graph.size(), 0) {
        for (const auto& p : set.movement_paths)
            for (size_t k = 0; k + 1 < p.edges.size(); ++k)
                m_counted.insert({*graph.index(p.edges[k]), *graph.index(p.edges[k + 1])});
        if (paper)
            for (const auto& ep : set.corridor.endpoints)
                if (auto i = graph.index(ep.edge)) (ep.entry ? m_targets_entry : m_targets_exit)[*i] = 1;
        for (size_t i = 0; i < graph.size(); ++i) {
            m_fringe_entry[i] = graph.backward(i).empty();
            m_fringe_exit[i] = graph.onward(i).empty();
        }
    }

    std::optional<std::pair<Route, MovementFallback>> route(const MovementPath& path, const std::string& id) const {
        std::vector<size_t> move;
        for (const auto& e : path.edges) move.push_back(*m_graph.index(e));
        for (int tier = 0; tier < 3; ++tier) {
            bool counted_only = tier < 2;
            auto before = nearest(move.front(), true, tier == 0 ? m_targets_entry : m_fringe_entry, counted_only);
            auto after = nearest(move.back(), false, tier == 0 ? m_targets_exit : m_fringe_exit, counted_only);
            if (before.empty() || after.empty()) continue;
            std::vector<size_t> edges(before.begin(), before.end() - 1);
            edges.insert(edges.end(), move.begin(), move.end());
            edges.insert(edges.end(), after.begin() + 1, after.end());
            std::unordered_set<size_t> seen(edges.begin(), edges.end());
            if (seen.size() != edges.size()) continue;  // it would drive a loop
            Route r{id, {}};
            for (size_t e : edges) r.edges.push_back(m_graph.id(e));
            MovementFallback f{path.row,
                               id,
                               r.edges.front(),
                               r.edges.back(),
                               tier > 0 && !m_targets_entry[edges.front()],
                               tier > 0 && !m_targets_exit[edges.back()],
                               !counted_only};
            return std::pair(std::move(r), f);
        }
        return std::nullopt;
    }

private:
    // The shortest path from edge e back to (upstream) or on to a target edge; empty if none.
    std::vector<size_t> nearest(size_t e, bool upstream, const std::vector<char>& target, bool counted_only) const {
        if (target[e]) return {e};
        SearchOptions o;
        o.backward = upstream;
        if (counted_only)
            o.step = [&](size_t a, size_t b) {
                return !m_index.of_junction(m_graph.edge(a).to) || m_counted.count({a, b}) > 0;
            };
        auto sp = shortest_paths(m_graph, {e}, o);
        std::optional<size_t> best;
        for (size_t i = 0; i < m_graph.size(); ++i)
            if (target[i] && sp.reached(i) && (!best || sp.dist[i] < sp.dist[*best])) best = i;
        return best ? sp.path(*best) : std::vector<size_t>{};
    }

    const EdgeGraph& m_graph;
    const SiteIndex& m_index;
    std::set<std::pair<size_t, size_t>> m_counted;  // consecutive edges of counted movements
    std::vector<char> m_targets_entry, m_targets_exit, m_fringe_entry, m_fringe_exit;
};

std::vector<char> served_rows(const std::vector<Route>& routes, const std::vector<MovementPath>& paths, size_t rows) {
    std::vector<char> served(rows, 0);
    for (const auto& carried : route_movements(routes, paths))
        for (size_t m : carried) served[m] = 1;
    return served;
}

// Adds a route of its own for each movement no route carries (MovementFallbacks).
void add_fallbacks(const EdgeGraph& graph, const SiteIndex& index, CandidateSet& set, std::vector<Route>& routes,
                   const CandidateOptions& options) {
    auto served = served_rows(routes, set.movement_paths, set.movement_paths.size());
    MovementFallbacks fallbacks(graph, index, set, options.endpoints == Endpoints::paper);
    std::set<std::vector<std::string>> known;
    for (const auto& r : routes) known.insert(r.edges);
    for (const auto& path : set.movement_paths) {
        if (served[path.row] || path.edges.empty()) continue;
        auto made = fallbacks.route(path, "r" + std::to_string(routes.size()));
        if (!made) continue;
        set.fallbacks.push_back(made->second);
        if (known.insert(made->first.edges).second) {
            routes.push_back(std::move(made->first));
            served = served_rows(routes, set.movement_paths, set.movement_paths.size());
        } else {
            set.fallbacks.back().route.clear();  // an earlier fallback route already makes it
        }
    }
}

}  // namespace

CandidateSet build_candidates(const net::Network& net, const movements::MovementTable& table,
                              const std::vector<sites::SiteJunction>& sites, const CandidateOptions& options,
                              const fs::path& work_dir) {
    CandidateSet set;
    EdgeGraph graph(net);
    SiteIndex index(graph, table, sites);
    set.corridor = find_corridor(net, table, sites, options);
    set.movement_paths = movement_paths(net, table, sites);
    auto routes = enumerate_routes(net, table, sites, set.corridor, options);
    if (options.endpoints == Endpoints::boundary) routes = extend_all_to_fringe(graph, index, routes, set.rejected);
    add_fallbacks(graph, index, set, routes, options);
    set.routes = confirm_with_duarouter(net, routes, work_dir, set.rejected);

    auto served = served_rows(set.routes, set.movement_paths, table.rows.size());
    for (size_t m = 0; m < table.rows.size(); ++m) {
        if (served[m]) continue;
        const auto& row = table.rows[m];
        std::string what = row.intersection + " " + row.approach + " " + std::string(1, row.movement) + " (" +
                           row.from_edge + " -> " + row.to_edge + ")";
        std::string reason;
        if (!net.find_edge(row.from_edge) || !net.find_edge(row.to_edge))
            reason = what + ": an edge of it is not in the network";
        else if (set.movement_paths[m].edges.empty())
            reason = what + ": passenger cars cannot drive from " + row.from_edge + " to " + row.to_edge;
        else
            reason = what + ": no route from a corridor entry to a corridor exit makes this movement";
        set.unserved.push_back({m, reason});
    }
    return set;
}

}  // namespace crossroads::demand
