// The corridor of counted intersections, found from the network's topology (lanes, priority,
// straightness), never from how the map names its streets or edges: a net without names or
// with renamed edges gives the same corridor. Names only break ties; --main-road overrides.
#include "demand/candidates.hpp"

#include "core/text.hpp"
#include "demand/graph.hpp"
#include "demand/site_index.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

namespace crossroads::demand {
namespace {

// A drivable path from one counted site to another that passes no third one.
struct SitePath {
    size_t from = 0, to = 0;  // site indices
    std::vector<size_t> edges;
    double length = 0;
};

// How much a path looks like a main road. Compared best first: of high priority along its
// whole length, straight on at every junction, wide, continuing straight through its sites to
// the next link, short; one name from end to end breaks the remaining ties.
struct RoadKey {
    int min_priority = 0;
    int turns = 0;  // 4 per left, right or turnaround, 1 per slight bend (SUMO's L and R)
    int min_lanes = 0;
    int continuations = 0;
    double length = 0;
    bool one_name = false;
    auto tied() const { return std::tuple(-min_priority, turns, -min_lanes, -continuations, length, !one_name); }
    bool better_than(const RoadKey& o) const { return tied() < o.tied(); }
};

int passenger_lanes(const net::Edge& e) {
    return static_cast<int>(
        std::count_if(e.lanes.begin(), e.lanes.end(), [](const net::Lane& l) { return l.allows_passenger(); }));
}

int turn_weight(char dir) {
    if (dir == 's') return 0;
    if (dir == 'L' || dir == 'R') return 1;
    return 4;
}

RoadKey road_key(const EdgeGraph& g, const SitePath& p) {
    RoadKey k;
    k.length = p.length;
    k.min_priority = std::numeric_limits<int>::max();
    k.min_lanes = std::numeric_limits<int>::max();
    k.one_name = !g.edge(p.edges.front()).name.empty();
    for (size_t i = 0; i < p.edges.size(); ++i) {
        const auto& e = g.edge(p.edges[i]);
        k.min_priority = std::min(k.min_priority, e.priority);
        k.min_lanes = std::min(k.min_lanes, passenger_lanes(e));
        if (e.name != g.edge(p.edges.front()).name) k.one_name = false;
        if (i > 0) k.turns += turn_weight(g.dir(p.edges[i - 1], p.edges[i]));
    }
    return k;
}

// Step 1. From every edge leaving a site, the shortest drivable path to each edge that enters
// another site, without passing through a third one.
std::vector<SitePath> site_paths(const EdgeGraph& graph, const SiteIndex& index) {
    const double search_limit = 3000;
    std::vector<SitePath> out;
    SearchOptions o;
    o.limit = search_limit;
    o.expand = [&](size_t x) { return !index.of_junction(graph.edge(x).to); };
    for (size_t s = 0; s < index.groups.size(); ++s)
        for (size_t e0 = 0; e0 < graph.size(); ++e0) {
            const auto& e = graph.edge(e0);
            if (!index.groups[s].count(e.from) || index.groups[s].count(e.to)) continue;
            auto sp = shortest_paths(graph, {e0}, o);
            for (size_t x = 0; x < graph.size(); ++x) {
                if (!sp.reached(x)) continue;
                auto t = index.of_junction(graph.edge(x).to);
                if (t && *t != s) out.push_back({s, *t, sp.path(x), sp.dist[x]});
            }
        }
    return out;
}

// The counted through movements, as (approach edge, exit edge): where the main road may go on
// through a site.
std::set<std::pair<size_t, size_t>> through_movements(const EdgeGraph& graph, const movements::MovementTable& table) {
    std::set<std::pair<size_t, size_t>> out;
    for (const auto& row : table.rows) {
        auto from = graph.index(row.from_edge), to = graph.index(row.to_edge);
        if (row.movement == 'T' && from && to) out.insert({*from, *to});
    }
    return out;
}

// Step 2. The links of the main road: per ordered pair of sites the most road-like path, then
// pairs taken best first into chains (each site at most two neighbours, no cycle, and the
// chain goes straight through a site where a through movement is counted).
class LinkChooser {
public:
    LinkChooser(const EdgeGraph& graph, const SiteIndex& index, const movements::MovementTable& table,
                const std::vector<SitePath>& paths)
        : m_graph(graph),
          m_through(through_movements(graph, table)),
          m_neighbours(index.groups.size()),
          m_root(index.groups.size()) {
        for (const auto& p : paths) {
            auto it = m_best.find({p.from, p.to});
            if (it == m_best.end() || road_key(graph, p).better_than(road_key(graph, it->second)))
                m_best[{p.from, p.to}] = p;
        }
        for (const auto& row : table.rows)
            if (row.movement == 'T') m_counts_through.insert(index.by_intersection.at(row.intersection));
        std::iota(m_root.begin(), m_root.end(), 0);
    }

    std::vector<SitePath> choose() {
        struct Pair {
            size_t a, b;
            RoadKey key;
        };
        std::vector<Pair> pairs;
        for (const auto& [ab, p] : m_best) {
            auto [a, b] = ab;
            if (a > b && m_best.count({b, a})) continue;  // the pair once, by its better direction
            RoadKey key = road_key(m_graph, p);
            if (auto back = m_best.find({b, a}); back != m_best.end()) {
                RoadKey k2 = road_key(m_graph, back->second);
                if (k2.better_than(key)) key = k2;
            }
            key.continuations = continuations(p);
            pairs.push_back({std::min(a, b), std::max(a, b), key});
        }
        std::stable_sort(pairs.begin(), pairs.end(),
                         [](const Pair& x, const Pair& y) { return x.key.better_than(y.key); });
        std::vector<SitePath> links;
        for (const auto& p : pairs) {
            if (!joinable(p.a, p.b)) continue;
            m_neighbours[p.a].push_back(p.b);
            m_neighbours[p.b].push_back(p.a);
            m_root[root(p.a)] = root(p.b);
            for (auto ab : {std::pair(p.a, p.b), std::pair(p.b, p.a)})
                if (auto it = m_best.find(ab); it != m_best.end()) links.push_back(it->second);
        }
        // In site order, as reports list them.
        std::sort(links.begin(), links.end(), [](const SitePath& x, const SitePath& y) {
            return std::pair(x.from, x.to) < std::pair(y.from, y.to);
        });
        return links;
    }

private:
    size_t root(size_t s) {
        while (m_root[s] != s) s = m_root[s] = m_root[m_root[s]];
        return s;
    }
    const SitePath* best(size_t a, size_t b) const {
        auto it = m_best.find({a, b});
        return it == m_best.end() ? nullptr : &it->second;
    }
    // The main road may go from `into` (a link ending at site s) on to `out` (one leaving it).
    bool straight_on(const SitePath* into, const SitePath* out) const {
        return into && out && m_through.count({into->edges.back(), out->edges.front()});
    }
    // The links a -> s -> b continue each other, in either direction.
    bool continues(size_t a, size_t s, size_t b) const {
        return straight_on(best(a, s), best(s, b)) || straight_on(best(b, s), best(s, a));
    }
    int continuations(const SitePath& p) const {
        int n = 0;
        for (auto [s, other] : {std::pair(p.from, p.to), std::pair(p.to, p.from)})
            for (const auto& [ab, q] : m_best)
                if (ab.first == s && ab.second != other && continues(other, s, ab.second)) {
                    ++n;
                    break;
                }
        return n;
    }
    bool joinable(size_t a, size_t b) {
        if (m_neighbours[a].size() >= 2 || m_neighbours[b].size() >= 2 || root(a) == root(b)) return false;
        for (auto [s, other] : {std::pair(a, b), std::pair(b, a)})
            for (size_t z : m_neighbours[s])
                if (m_counts_through.count(s) && !continues(z, s, other)) return false;
        return true;
    }

    const EdgeGraph& m_graph;
    std::set<std::pair<size_t, size_t>> m_through;
    std::map<std::pair<size_t, size_t>, SitePath> m_best;
    std::set<size_t> m_counts_through;
    std::vector<std::vector<size_t>> m_neighbours;
    std::vector<size_t> m_root;
};

bool name_matches(const std::string& edge_name, const std::string& wanted) {
    return !wanted.empty() && to_lower(edge_name).find(to_lower(trim(wanted))) != std::string::npos;
}

// --main-road NAME: only paths that carry the name from end to end (their first and last
// edge, and at least 90% of their length) may be links.
std::vector<SitePath> named_paths(const EdgeGraph& graph, std::vector<SitePath> paths, const std::string& wanted) {
    auto carries = [&](const SitePath& p) {
        auto on = [&](size_t e) { return name_matches(graph.edge(e).name, wanted); };
        double named = 0;
        for (size_t e : p.edges)
            if (on(e)) named += graph.edge(e).length();
        return on(p.edges.front()) && on(p.edges.back()) && named >= 0.9 * p.length;
    };
    paths.erase(std::remove_if(paths.begin(), paths.end(), [&](const SitePath& p) { return !carries(p); }),
                paths.end());
    return paths;
}

// Step 3. The chain in order for reports: walked from a site with a single neighbour.
std::vector<std::string> order_chain(const std::vector<Link>& links, const SiteIndex& index) {
    std::map<size_t, std::set<size_t>> nb;
    for (const auto& l : links) {
        size_t a = index.by_intersection.at(l.from_site), b = index.by_intersection.at(l.to_site);
        nb[a].insert(b);
        nb[b].insert(a);
    }
    std::vector<std::string> chain;
    std::set<size_t> seen;
    auto walk = [&](size_t start) {
        for (size_t cur = start;;) {
            seen.insert(cur);
            chain.push_back(index.names[cur]);
            auto next = std::find_if(nb[cur].begin(), nb[cur].end(), [&](size_t n) { return !seen.count(n); });
            if (next == nb[cur].end()) break;
            cur = *next;
        }
    };
    for (auto& [s, n] : nb)
        if (n.size() == 1 && !seen.count(s)) walk(s);
    for (auto& [s, n] : nb)
        if (!seen.count(s)) walk(s);
    return chain;
}

// Steps 4 and 5 share what has been found so far: the main road's edges and the side-street
// chains already followed.
class CorridorBuilder {
public:
    CorridorBuilder(const net::Network& net, const movements::MovementTable& table, const SiteIndex& index,
                    const EdgeGraph& graph, const CandidateOptions& options)
        : m_net(net), m_table(table), m_index(index), m_graph(graph), m_options(options) {}

    Corridor build(const std::vector<SitePath>& links) {
        add_links(links);
        m_corridor.chain = order_chain(m_corridor.links, m_index);
        main_road_ends();
        side_streets();
        uncounted_junctions();
        collect_edges();
        return std::move(m_corridor);
    }

private:
    void add_links(const std::vector<SitePath>& links) {
        std::map<std::string, double> names;  // for reports: the name most of the links carry
        for (const auto& c : links) {
            Link link;
            link.from_site = m_index.names[c.from];
            link.to_site = m_index.names[c.to];
            link.length = c.length;
            for (size_t k = 0; k < c.edges.size(); ++k) {
                link.edges.push_back(m_graph.id(c.edges[k]));
                m_main.insert(c.edges[k]);
                names[m_graph.edge(c.edges[k]).name] += m_graph.edge(c.edges[k]).length();
                if (k + 1 < c.edges.size()) link.uncounted_junctions.push_back(m_graph.edge(c.edges[k]).to);
            }
            m_link_first.insert(c.edges.front());
            m_link_last.insert(c.edges.back());
            m_chain_sites.insert(c.from);
            m_chain_sites.insert(c.to);
            m_corridor.links.push_back(std::move(link));
        }
        m_corridor.main_road_name = m_options.main_road;
        double most = 0;
        for (const auto& [n, length] : names)
            if (m_options.main_road.empty() && !n.empty() && length > most) {
                most = length;
                m_corridor.main_road_name = n;
            }
    }

    bool on_named_road(size_t e) const { return name_matches(m_graph.edge(e).name, m_options.main_road); }

    // Step 4. Where the main road enters and leaves the chain at its ends: the counted through
    // movements that continue a link (with --main-road, any counted edge of that name), each
    // followed away from the corridor.
    void main_road_ends() {
        std::set<size_t> inward, outward;
        for (const auto& row : m_table.rows) {
            auto from = m_graph.index(row.from_edge), to = m_graph.index(row.to_edge);
            if (!from || !to) continue;
            if (!m_options.main_road.empty()) {
                if (on_named_road(*from) && !m_main.count(*from)) inward.insert(*from);
                if (on_named_road(*to) && !m_main.count(*to)) outward.insert(*to);
                continue;
            }
            if (!m_chain_sites.count(m_index.by_intersection.at(row.intersection)) || row.movement != 'T') continue;
            if (m_link_last.count(*from) && !m_main.count(*to)) outward.insert(*to);
            if (m_link_first.count(*to) && !m_main.count(*from)) inward.insert(*from);
        }
        for (size_t e : outward) {
            size_t end = extend(e, true);
            m_corridor.endpoints.push_back({m_graph.id(end), false, EndpointKind::main_road, m_graph.edge(e).from,
                                            m_index.names[*m_index.of_junction(m_graph.edge(e).from)], m_graph.id(e)});
        }
        for (size_t e : inward) {
            size_t end = extend(e, false);
            m_corridor.endpoints.push_back({m_graph.id(end), true, EndpointKind::main_road, m_graph.edge(e).to,
                                            m_index.names[*m_index.of_junction(m_graph.edge(e).to)], m_graph.id(e)});
        }
    }

    // The edge that continues `e` as the same road (downstream when `forward`, else upstream):
    // straight on rather than a slight bend, then of the highest priority, the most lanes, the
    // same name. Never a turn: the main road ends where it would have to turn.
    std::optional<size_t> continuation(size_t e, bool forward) const {
        std::optional<size_t> best;
        auto key = [&](size_t n) {
            char dir = forward ? m_graph.dir(e, n) : m_graph.dir(n, e);
            const auto& ne = m_graph.edge(n);
            return std::tuple(turn_weight(dir), -ne.priority, -passenger_lanes(ne), ne.name != m_graph.edge(e).name);
        };
        for (size_t n : forward ? m_graph.onward(e) : m_graph.backward(e)) {
            if (m_main.count(n) || std::get<0>(key(n)) > 1) continue;
            if (!m_options.main_road.empty() && !on_named_road(n)) continue;
            if (!best || key(n) < key(*best)) best = n;
        }
        return best;
    }

    // Follows the main road from e away from the chain up to the network's fringe, a counted
    // site, a signal nobody counted (no route starts behind it) or max_extension; returns the
    // last edge.
    size_t extend(size_t e, bool forward) {
        size_t last = e;
        double length = m_graph.edge(e).length();
        m_main.insert(e);
        auto stops_at = [&](const std::string& junction) {
            return m_index.of_junction(junction).has_value() || is_signal(m_net, junction) ||
                   length >= m_options.max_extension;
        };
        while (!stops_at(forward ? m_graph.edge(last).to : m_graph.edge(last).from)) {
            auto next = continuation(last, forward);
            if (!next) break;
            last = *next;
            m_main.insert(last);
            length += m_graph.edge(last).length();
        }
        return last;
    }

    bool plain(const std::string& junction) const {
        return !m_index.of_junction(junction) && !is_signal(m_net, junction);
    }
    // A side street's approach (or exit) followed upstream (downstream) through plain nodes,
    // one way in and one way out, to the previous (next) junction; each is followed once.
    size_t follow_side(size_t e, bool upstream) {
        auto& memo = upstream ? m_entry_of : m_exit_of;
        if (auto it = memo.find(e); it != memo.end()) return it->second;
        const size_t start = e;
        double length = m_graph.edge(e).length();
        m_side.insert(e);
        for (;;) {
            auto next = upstream ? m_graph.backward(e) : m_graph.onward(e);
            if (next.size() != 1) break;
            auto back = upstream ? m_graph.onward(next[0]) : m_graph.backward(next[0]);
            const std::string& node = upstream ? m_graph.edge(e).from : m_graph.edge(e).to;
            if (back.size() != 1 || !plain(node) || length >= m_options.max_side_extension || m_side.count(next[0]) ||
                m_main.count(next[0]))
                break;
            e = next[0];
            m_side.insert(e);
            length += m_graph.edge(e).length();
        }
        memo[start] = e;
        return e;
    }
    void add_endpoint(Endpoint ep) {
        if (m_seen_endpoints.insert({ep.edge, ep.entry}).second) m_corridor.endpoints.push_back(std::move(ep));
    }

    // Step 5a. Side streets: every counted approach and exit that is not the main road.
    void side_streets() {
        for (const auto& ep : m_corridor.endpoints) m_seen_endpoints.insert({ep.edge, ep.entry});
        for (const auto& row : m_table.rows) {
            auto from = m_graph.index(row.from_edge), to = m_graph.index(row.to_edge);
            size_t site = m_index.by_intersection.at(row.intersection);
            if (from && !m_main.count(*from) && !m_index.inside(site, m_graph.edge(*from)))
                add_endpoint({m_graph.id(follow_side(*from, true)), true, EndpointKind::side_street, row.junction,
                              row.intersection, row.from_edge});
            if (to && !m_main.count(*to) && !m_index.inside(site, m_graph.edge(*to)))
                add_endpoint({m_graph.id(follow_side(*to, false)), false, EndpointKind::side_street, row.junction,
                              row.intersection, row.to_edge});
        }
    }

    // Step 5b. Junctions on the links between counted sites (driveways, minor streets): their
    // edges that feed the main road are entries, those it feeds are exits.
    void uncounted_junctions() {
        auto touches = [&](const std::vector<size_t>& list) {
            return std::any_of(list.begin(), list.end(), [&](size_t n) { return m_main.count(n) > 0; });
        };
        for (const auto& link : m_corridor.links)
            for (const auto& junction_id : link.uncounted_junctions) {
                const net::Junction* j = m_net.find_junction(junction_id);
                if (!j) continue;
                for (const auto& in : j->incoming_edges) {
                    auto x = m_graph.index(in);
                    if (x && !m_main.count(*x) && touches(m_graph.successors(*x)))
                        add_endpoint(
                            {m_graph.id(follow_side(*x, true)), true, EndpointKind::uncounted, junction_id, "", in});
                }
                for (const auto& out : j->outgoing_edges) {
                    auto y = m_graph.index(out);
                    if (y && !m_main.count(*y) && touches(m_graph.predecessors(*y)))
                        add_endpoint(
                            {m_graph.id(follow_side(*y, false)), false, EndpointKind::uncounted, junction_id, "", out});
                }
            }
    }

    // Step 6. Every edge a candidate may use.
    void collect_edges() {
        for (size_t e : m_main) {
            m_corridor.main_road.insert(m_graph.id(e));
            m_corridor.edges.insert(m_graph.id(e));
        }
        for (size_t e : m_side) m_corridor.edges.insert(m_graph.id(e));
        for (size_t i = 0; i < m_graph.size(); ++i)
            for (size_t s = 0; s < m_index.groups.size(); ++s)
                if (m_index.inside(s, m_graph.edge(i))) m_corridor.edges.insert(m_graph.id(i));
        for (const auto& row : m_table.rows) {
            if (m_graph.index(row.from_edge)) m_corridor.edges.insert(row.from_edge);
            if (m_graph.index(row.to_edge)) m_corridor.edges.insert(row.to_edge);
        }
    }

    const net::Network& m_net;
    const movements::MovementTable& m_table;
    const SiteIndex& m_index;
    const EdgeGraph& m_graph;
    const CandidateOptions& m_options;
    Corridor m_corridor;
    std::unordered_set<size_t> m_main;  // main road: links and extensions
    std::unordered_set<size_t> m_side;  // side-street chains
    std::unordered_set<size_t> m_link_first, m_link_last;
    std::set<size_t> m_chain_sites;
    std::unordered_map<size_t, size_t> m_entry_of, m_exit_of;
    std::set<std::pair<std::string, bool>> m_seen_endpoints;
};

}  // namespace

Corridor find_corridor(const net::Network& net, const movements::MovementTable& table,
                       const std::vector<sites::SiteJunction>& sites, const CandidateOptions& options) {
    EdgeGraph graph(net);
    SiteIndex index(graph, table, sites);
    auto paths = site_paths(graph, index);
    if (!options.main_road.empty()) paths = named_paths(graph, std::move(paths), options.main_road);
    auto links = LinkChooser(graph, index, table, paths).choose();
    return CorridorBuilder(net, table, index, graph, options).build(links);
}

}  // namespace crossroads::demand
