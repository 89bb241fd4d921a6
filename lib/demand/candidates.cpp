#include "demand/candidates.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "demand/graph.hpp"
#include "report/svg.hpp"
#include "sumo/tools.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <unordered_map>

namespace crossroads::demand {
namespace fs = std::filesystem;
using detail::EdgeGraph;

const char* endpoint_kind_name(EndpointKind kind) {
    switch (kind) {
    case EndpointKind::main_road: return "main_road";
    case EndpointKind::side_street: return "side_street";
    case EndpointKind::uncounted: return "uncounted";
    }
    return "?";
}

std::vector<std::unordered_set<std::string>> site_groups(const std::vector<movements::SiteJunction>& sites) {
    std::vector<std::unordered_set<std::string>> groups;
    for (const auto& s : sites) {
        std::unordered_set<std::string> g{s.junction};
        g.insert(s.extra_junctions.begin(), s.extra_junctions.end());
        groups.push_back(std::move(g));
    }
    return groups;
}

namespace {

// Count sites by intersection id and by junction. A movement row whose intersection is not in
// `sites` (a table read back from movements.csv) is given a site of its own junction.
//
// A site's group is the junctions its counted movements really pass: the site junction and
// those extra_junctions that lie on the path of one of its movements. A nearby junction the
// mapping left out (a driveway beside the stop line) is not part of the site: it is an
// uncounted junction where vehicles may enter or leave.
struct SiteIndex {
    std::vector<std::string> names;
    std::vector<std::unordered_set<std::string>> groups;
    std::unordered_map<std::string, size_t> by_intersection;
    std::unordered_map<std::string, size_t> by_junction;
    std::vector<std::vector<size_t>> paths;  // per movement row: edge indices from_edge ... to_edge, or empty

    SiteIndex(const EdgeGraph& graph, const movements::MovementTable& table,
              const std::vector<movements::SiteJunction>& sites) {
        auto all = sites;
        for (const auto& row : table.rows) {
            bool known = std::any_of(all.begin(), all.end(),
                                     [&](const movements::SiteJunction& s) { return s.intersection == row.intersection; });
            if (!known) all.push_back({row.intersection, row.junction, {}, ""});
        }
        auto candidates = site_groups(all);
        for (size_t i = 0; i < all.size(); ++i) {
            names.push_back(all[i].intersection);
            by_intersection.emplace(all[i].intersection, i);
            groups.push_back({all[i].junction});
        }
        for (const auto& row : table.rows) {
            size_t site = by_intersection.at(row.intersection);
            paths.push_back(find_path(graph, row, candidates[site]));
            const auto& p = paths.back();
            for (size_t k = 0; k + 1 < p.size(); ++k) groups[site].insert(graph.edge(p[k]).to);
        }
        for (size_t i = 0; i < groups.size(); ++i)
            for (const auto& j : groups[i]) by_junction.emplace(j, i);
    }
    // Breadth-first through the candidate group's own edges: the short internal path of a
    // divided road crossing, or the direct connection.
    static std::vector<size_t> find_path(const EdgeGraph& graph, const movements::MappedMovement& row,
                                         const std::unordered_set<std::string>& group) {
        auto from = graph.index(row.from_edge);
        auto to = graph.index(row.to_edge);
        if (!from || !to) return {};
        std::unordered_map<size_t, size_t> parent{{*from, *from}};
        std::queue<size_t> queue;
        queue.push(*from);
        while (!queue.empty()) {
            size_t e = queue.front();
            queue.pop();
            for (size_t n : graph.successors(e)) {
                if (parent.count(n)) continue;
                if (n == *to) {
                    std::vector<size_t> path{n};
                    for (size_t x = e;; x = parent.at(x)) {
                        path.push_back(x);
                        if (x == *from) break;
                    }
                    std::reverse(path.begin(), path.end());
                    return path;
                }
                const auto& ne = graph.edge(n);
                if (!group.count(ne.from) || !group.count(ne.to)) continue;
                parent.emplace(n, e);
                queue.push(n);
            }
        }
        return {};
    }
    std::optional<size_t> of_junction(const std::string& junction) const {
        auto it = by_junction.find(junction);
        if (it == by_junction.end()) return std::nullopt;
        return it->second;
    }
    bool inside(size_t site, const net::Edge& e) const {
        return groups[site].count(e.from) && groups[site].count(e.to);
    }
};

bool is_signal(const net::Network& net, const std::string& junction) {
    const net::Junction* j = net.find_junction(junction);
    return j && j->type.rfind("traffic_light", 0) == 0;
}

bool name_matches(const std::string& edge_name, const std::string& wanted) {
    return !wanted.empty() && to_lower(edge_name).find(to_lower(trim(wanted))) != std::string::npos;
}

} // namespace

std::vector<MovementPath> movement_paths(const net::Network& net, const movements::MovementTable& table,
                                         const std::vector<movements::SiteJunction>& sites) {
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

Corridor find_corridor(const net::Network& net, const movements::MovementTable& table,
                       const std::vector<movements::SiteJunction>& sites, const CandidateOptions& options) {
    EdgeGraph graph(net);
    SiteIndex index(graph, table, sites);
    Corridor corridor;

    // 1. Links: from every edge leaving a site, the shortest drivable path to the next site,
    // without passing through another one.
    struct Candidate {
        std::vector<size_t> edges;
        double length = 0;
    };
    // Per (from site, to site, edge leaving, edge entering): the shortest path.
    std::map<std::tuple<size_t, size_t, size_t, size_t>, Candidate> found;
    const double search_limit = 3000;
    for (size_t s = 0; s < index.groups.size(); ++s) {
        for (size_t e0 = 0; e0 < graph.size(); ++e0) {
            const auto& e = graph.edge(e0);
            if (!index.groups[s].count(e.from) || index.groups[s].count(e.to)) continue;
            std::unordered_map<size_t, double> dist{{e0, e.length()}};
            std::unordered_map<size_t, size_t> parent{{e0, e0}};
            using Item = std::pair<double, size_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
            heap.push({e.length(), e0});
            while (!heap.empty()) {
                auto [d, x] = heap.top();
                heap.pop();
                if (d > dist.at(x)) continue;
                auto t = index.of_junction(graph.edge(x).to);
                if (t) {
                    if (*t != s) {
                        auto& best = found[{s, *t, e0, x}];
                        if (best.edges.empty() || d < best.length) {
                            best.edges.clear();
                            for (size_t y = x;; y = parent.at(y)) {
                                best.edges.push_back(y);
                                if (y == e0) break;
                            }
                            std::reverse(best.edges.begin(), best.edges.end());
                            best.length = d;
                        }
                    }
                    continue;
                }
                if (d > search_limit) continue;
                for (size_t n : graph.onward(x)) {
                    double nd = d + graph.edge(n).length();
                    auto it = dist.find(n);
                    if (it != dist.end() && it->second <= nd) continue;
                    dist[n] = nd;
                    parent[n] = x;
                    heap.push({nd, n});
                }
            }
        }
    }

    // 2. The main road: the name that the paths between the most pairs of sites carry from end
    // to end (at least 90% of their length, and their first and last edge), or the name asked
    // for. A path that leaves the road (round a block, through a side street) does not qualify.
    auto carries_name = [&](const Candidate& c, const std::function<bool(const net::Edge&)>& match) {
        double named = 0;
        for (size_t e : c.edges)
            if (match(graph.edge(e))) named += graph.edge(e).length();
        return match(graph.edge(c.edges.front())) && match(graph.edge(c.edges.back())) && named >= 0.9 * c.length;
    };
    std::string main_name;
    if (!options.main_road.empty()) {
        main_name = options.main_road;
    } else {
        std::map<std::string, std::set<std::pair<size_t, size_t>>> pairs;
        for (const auto& [key, c] : found) {
            const std::string& n = graph.edge(c.edges.front()).name;
            if (carries_name(c, [&](const net::Edge& e) { return e.name == n; }))
                pairs[n].insert({std::min(std::get<0>(key), std::get<1>(key)), std::max(std::get<0>(key), std::get<1>(key))});
        }
        size_t best = 0;
        for (const auto& [n, p] : pairs)
            if (p.size() > best) {
                best = p.size();
                main_name = n;
            }
    }
    corridor.main_road_name = main_name;
    auto on_main = [&](const net::Edge& e) {
        return options.main_road.empty() ? e.name == main_name : name_matches(e.name, options.main_road);
    };
    // Per pair of sites, the shortest path along the main road.
    std::map<std::pair<size_t, size_t>, Candidate> links;
    for (const auto& [key, c] : found) {
        if (!carries_name(c, on_main)) continue;
        auto& best = links[{std::get<0>(key), std::get<1>(key)}];
        if (best.edges.empty() || c.length < best.length) best = c;
    }

    std::unordered_set<size_t> main_edges;
    std::unordered_set<size_t> link_first, link_last;
    std::set<size_t> chain_sites;
    for (const auto& [key, c] : links) {
        Link link;
        link.from_site = index.names[key.first];
        link.to_site = index.names[key.second];
        link.length = c.length;
        for (size_t k = 0; k < c.edges.size(); ++k) {
            link.edges.push_back(graph.id(c.edges[k]));
            main_edges.insert(c.edges[k]);
            if (k + 1 < c.edges.size()) link.uncounted_junctions.push_back(graph.edge(c.edges[k]).to);
        }
        link_first.insert(c.edges.front());
        link_last.insert(c.edges.back());
        chain_sites.insert(key.first);
        chain_sites.insert(key.second);
        corridor.links.push_back(std::move(link));
    }

    // Order the chain for reports: walk from a site with a single neighbour.
    {
        std::map<size_t, std::set<size_t>> nb;
        for (const auto& l : corridor.links) {
            size_t a = index.by_intersection.at(l.from_site), b = index.by_intersection.at(l.to_site);
            nb[a].insert(b);
            nb[b].insert(a);
        }
        std::set<size_t> seen;
        auto walk = [&](size_t start) {
            for (size_t cur = start;;) {
                seen.insert(cur);
                corridor.chain.push_back(index.names[cur]);
                auto next = std::find_if(nb[cur].begin(), nb[cur].end(), [&](size_t n) { return !seen.count(n); });
                if (next == nb[cur].end()) break;
                cur = *next;
            }
        };
        for (auto& [s, n] : nb)
            if (n.size() == 1 && !seen.count(s)) walk(s);
        for (auto& [s, n] : nb)
            if (!seen.count(s)) walk(s);
    }

    // 3. Where the main road enters and leaves the chain at its ends: the counted through
    // movements that continue a link (or, with --main-road, any counted edge of that name).
    std::set<size_t> inward, outward;
    for (const auto& row : table.rows) {
        auto from = graph.index(row.from_edge), to = graph.index(row.to_edge);
        if (!from || !to) continue;
        size_t site = index.by_intersection.at(row.intersection);
        if (!options.main_road.empty()) {
            if (on_main(graph.edge(*from)) && !main_edges.count(*from)) inward.insert(*from);
            if (on_main(graph.edge(*to)) && !main_edges.count(*to)) outward.insert(*to);
            continue;
        }
        if (!chain_sites.count(site) || row.movement != 'T') continue;
        if (link_last.count(*from) && !main_edges.count(*to)) outward.insert(*to);
        if (link_first.count(*to) && !main_edges.count(*from)) inward.insert(*from);
    }

    auto stops_at = [&](const std::string& junction, double length) {
        return index.of_junction(junction).has_value() || is_signal(net, junction) || length >= options.max_extension;
    };
    auto same_road = [&](size_t a, size_t b) {
        return graph.edge(a).name == graph.edge(b).name && graph.dir(a, b) == 's';
    };
    for (size_t e : outward) {
        std::vector<size_t> ext{e};
        double length = graph.edge(e).length();
        while (!stops_at(graph.edge(ext.back()).to, length)) {
            std::optional<size_t> next;
            for (size_t n : graph.onward(ext.back()))
                if (same_road(ext.back(), n) && !main_edges.count(n)) next = n;
            if (!next) break;
            ext.push_back(*next);
            main_edges.insert(*next);
            length += graph.edge(*next).length();
        }
        main_edges.insert(e);
        corridor.endpoints.push_back({graph.id(ext.back()), false, EndpointKind::main_road, graph.edge(e).from,
                                      index.names[*index.of_junction(graph.edge(e).from)], graph.id(e)});
    }
    for (size_t e : inward) {
        std::vector<size_t> ext{e};
        double length = graph.edge(e).length();
        while (!stops_at(graph.edge(ext.back()).from, length)) {
            std::optional<size_t> prev;
            for (size_t p : graph.backward(ext.back()))
                if (same_road(p, ext.back()) && !main_edges.count(p)) prev = p;
            if (!prev) break;
            ext.push_back(*prev);
            main_edges.insert(*prev);
            length += graph.edge(*prev).length();
        }
        main_edges.insert(e);
        corridor.endpoints.push_back({graph.id(ext.back()), true, EndpointKind::main_road, graph.edge(e).to,
                                      index.names[*index.of_junction(graph.edge(e).to)], graph.id(e)});
    }

    // 4. Side streets and uncounted junctions: approach edges followed upstream through plain
    // nodes (one way in, one way out) to the previous junction; exits downstream likewise.
    std::unordered_set<size_t> chain_edges;
    auto plain = [&](const std::string& junction) {
        return !index.of_junction(junction) && !is_signal(net, junction);
    };
    std::unordered_map<size_t, size_t> entry_of, exit_of;  // each approach is followed once
    auto entry_chain = [&](size_t e) {
        if (auto it = entry_of.find(e); it != entry_of.end()) return it->second;
        const size_t start = e;
        double length = graph.edge(e).length();
        chain_edges.insert(e);
        for (;;) {
            auto back = graph.backward(e);
            if (back.size() != 1 || graph.onward(back[0]).size() != 1 || !plain(graph.edge(e).from) ||
                length >= options.max_side_extension || chain_edges.count(back[0]) || main_edges.count(back[0]))
                break;
            e = back[0];
            chain_edges.insert(e);
            length += graph.edge(e).length();
        }
        entry_of[start] = e;
        return e;
    };
    auto exit_chain = [&](size_t e) {
        if (auto it = exit_of.find(e); it != exit_of.end()) return it->second;
        const size_t start = e;
        double length = graph.edge(e).length();
        chain_edges.insert(e);
        for (;;) {
            auto on = graph.onward(e);
            if (on.size() != 1 || graph.backward(on[0]).size() != 1 || !plain(graph.edge(e).to) ||
                length >= options.max_side_extension || chain_edges.count(on[0]) || main_edges.count(on[0]))
                break;
            e = on[0];
            chain_edges.insert(e);
            length += graph.edge(e).length();
        }
        exit_of[start] = e;
        return e;
    };
    std::set<std::pair<std::string, bool>> seen_endpoints;
    for (const auto& ep : corridor.endpoints) seen_endpoints.insert({ep.edge, ep.entry});
    auto add_endpoint = [&](Endpoint ep) {
        if (seen_endpoints.insert({ep.edge, ep.entry}).second) corridor.endpoints.push_back(std::move(ep));
    };
    for (const auto& row : table.rows) {
        auto from = graph.index(row.from_edge), to = graph.index(row.to_edge);
        size_t site = index.by_intersection.at(row.intersection);
        if (from && !main_edges.count(*from) && !index.inside(site, graph.edge(*from)))
            add_endpoint({graph.id(entry_chain(*from)), true, EndpointKind::side_street, row.junction, row.intersection,
                          row.from_edge});
        if (to && !main_edges.count(*to) && !index.inside(site, graph.edge(*to)))
            add_endpoint({graph.id(exit_chain(*to)), false, EndpointKind::side_street, row.junction, row.intersection,
                          row.to_edge});
    }
    for (const auto& link : corridor.links) {
        for (const auto& junction_id : link.uncounted_junctions) {
            const net::Junction* j = net.find_junction(junction_id);
            if (!j) continue;
            for (const auto& in : j->incoming_edges) {
                auto x = graph.index(in);
                if (!x || main_edges.count(*x)) continue;
                bool feeds = std::any_of(graph.successors(*x).begin(), graph.successors(*x).end(),
                                         [&](size_t n) { return main_edges.count(n) > 0; });
                if (feeds) add_endpoint({graph.id(entry_chain(*x)), true, EndpointKind::uncounted, junction_id, "", in});
            }
            for (const auto& out : j->outgoing_edges) {
                auto y = graph.index(out);
                if (!y || main_edges.count(*y)) continue;
                bool fed = std::any_of(graph.predecessors(*y).begin(), graph.predecessors(*y).end(),
                                       [&](size_t p) { return main_edges.count(p) > 0; });
                if (fed) add_endpoint({graph.id(exit_chain(*y)), false, EndpointKind::uncounted, junction_id, "", out});
            }
        }
    }

    for (size_t e : main_edges) {
        corridor.main_road.insert(graph.id(e));
        corridor.edges.insert(graph.id(e));
    }
    for (size_t e : chain_edges) corridor.edges.insert(graph.id(e));
    for (size_t i = 0; i < graph.size(); ++i)
        for (size_t s = 0; s < index.groups.size(); ++s)
            if (index.inside(s, graph.edge(i))) corridor.edges.insert(graph.id(i));
    for (const auto& row : table.rows) {
        if (graph.index(row.from_edge)) corridor.edges.insert(row.from_edge);
        if (graph.index(row.to_edge)) corridor.edges.insert(row.to_edge);
    }
    return corridor;
}

std::vector<Route> enumerate_routes(const net::Network& net, const movements::MovementTable& table,
                                    const std::vector<movements::SiteJunction>& sites,
                                    const Corridor& corridor, const CandidateOptions& options) {
    EdgeGraph graph(net);
    SiteIndex index(graph, table, sites);
    auto paths = movement_paths(net, table, sites);

    // Per site and approach edge, the counted movements (as edge index paths) it may take.
    std::map<std::pair<size_t, size_t>, std::vector<std::vector<size_t>>> moves;
    for (const auto& p : paths) {
        if (p.edges.empty()) continue;
        std::vector<size_t> idx;
        for (const auto& e : p.edges) idx.push_back(*graph.index(e));
        moves[{index.by_intersection.at(table.rows[p.row].intersection), idx.front()}].push_back(idx);
    }
    std::vector<char> allowed(graph.size(), 0), is_exit(graph.size(), 0);
    for (const auto& e : corridor.edges)
        if (auto i = graph.index(e)) allowed[*i] = 1;
    for (const auto& ep : corridor.endpoints)
        if (!ep.entry)
            if (auto i = graph.index(ep.edge)) is_exit[*i] = 1;

    // Left (and U-) turns out of and into driveways, unless allowed (CandidateOptions).
    std::set<std::pair<size_t, size_t>> forbidden;
    auto is_left = [](char dir) { return dir == 'l' || dir == 'L' || dir == 't'; };
    if (!options.driveway_left_turns)
        for (const auto& ep : corridor.endpoints) {
            if (ep.kind != EndpointKind::uncounted) continue;
            auto attach = graph.index(ep.attach_edge);
            if (!attach) continue;
            if (ep.entry) {
                for (size_t n : graph.successors(*attach))
                    if (is_left(graph.dir(*attach, n))) forbidden.insert({*attach, n});
            } else {
                for (size_t p : graph.predecessors(*attach))
                    if (is_left(graph.dir(p, *attach))) forbidden.insert({p, *attach});
            }
        }

    std::vector<Route> routes;
    std::vector<size_t> path;
    std::vector<char> on_path(graph.size(), 0);
    std::function<void(size_t, int)> walk = [&](size_t e, int carried) {
        if (is_exit[e]) {
            if (carried > 0) {
                if (routes.size() >= options.max_routes)
                    throw Error("more than " + std::to_string(options.max_routes) +
                                " candidate routes; name the main road with --main-road or shorten the corridor");
                Route r;
                r.id = "r" + std::to_string(routes.size());
                for (size_t x : path) r.edges.push_back(graph.id(x));
                routes.push_back(std::move(r));
            }
            return;
        }
        auto site = index.of_junction(graph.edge(e).to);
        if (site) {
            auto it = moves.find({*site, e});
            if (it == moves.end()) return;  // only counted movements cross a counted site
            for (const auto& m : it->second) {
                bool loop = std::any_of(m.begin() + 1, m.end(), [&](size_t x) { return on_path[x] != 0; });
                if (loop) continue;
                for (auto x = m.begin() + 1; x != m.end(); ++x) {
                    path.push_back(*x);
                    on_path[*x] = 1;
                }
                walk(m.back(), carried + 1);
                for (auto x = m.begin() + 1; x != m.end(); ++x) {
                    on_path[*x] = 0;
                    path.pop_back();
                }
            }
            return;
        }
        for (size_t n : graph.onward(e)) {
            if (!allowed[n] || on_path[n] || forbidden.count({e, n})) continue;
            path.push_back(n);
            on_path[n] = 1;
            walk(n, carried);
            on_path[n] = 0;
            path.pop_back();
        }
    };
    for (const auto& ep : corridor.endpoints) {
        if (!ep.entry) continue;
        auto s = graph.index(ep.edge);
        if (!s) continue;
        path = {*s};
        on_path[*s] = 1;
        walk(*s, 0);
        on_path[*s] = 0;
    }
    return routes;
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
    std::vector<long> to_source;  // predecessor towards a source, -1 none, -2 itself a source
    std::vector<long> to_sink;

    FringePaths(const EdgeGraph& g, const std::unordered_set<std::string>& blocked) {
        to_source = search(g, true, blocked);
        to_sink = search(g, false, blocked);
    }
    static std::vector<long> search(const EdgeGraph& g, bool from_sources, const std::unordered_set<std::string>& blocked) {
        std::vector<double> dist(g.size(), std::numeric_limits<double>::infinity());
        std::vector<long> parent(g.size(), -1);
        using Item = std::pair<double, size_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
        for (size_t i = 0; i < g.size(); ++i) {
            bool fringe = from_sources ? g.backward(i).empty() : g.onward(i).empty();
            if (fringe) {
                dist[i] = 0;
                parent[i] = -2;
                heap.push({0, i});
            }
        }
        while (!heap.empty()) {
            auto [d, x] = heap.top();
            heap.pop();
            if (d > dist[x]) continue;
            if (blocked.count(from_sources ? g.edge(x).to : g.edge(x).from)) continue;
            for (size_t n : from_sources ? g.onward(x) : g.backward(x)) {
                double nd = d + g.edge(x).length();
                if (nd < dist[n]) {
                    dist[n] = nd;
                    parent[n] = static_cast<long>(x);
                    heap.push({nd, n});
                }
            }
        }
        return parent;
    }
};

std::optional<std::vector<std::string>> extend_to_fringe(const EdgeGraph& g, const FringePaths& f,
                                                         const std::vector<std::string>& edges) {
    size_t first = *g.index(edges.front()), last = *g.index(edges.back());
    if (f.to_source[first] == -1 || f.to_sink[last] == -1) return std::nullopt;
    std::vector<std::string> out;
    for (long x = f.to_source[first]; x >= 0; x = f.to_source[x]) out.push_back(g.id(x));
    std::reverse(out.begin(), out.end());
    out.insert(out.end(), edges.begin(), edges.end());
    for (long x = f.to_sink[last]; x >= 0; x = f.to_sink[x]) out.push_back(g.id(x));
    std::unordered_set<std::string> seen;
    for (const auto& e : out)
        if (!seen.insert(e).second) return std::nullopt;  // the way to the fringe loops through the route
    return out;
}

// Items [from, to) of v, space-separated (a route's via edges).
std::string join(const std::vector<std::string>& v, size_t from, size_t to) {
    return crossroads::join({v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to)}, " ");
}

// One duarouter call for all candidates: each route becomes a trip from its first to its last
// edge via every edge between, so duarouter either confirms exactly our path or reports it.
std::vector<Route> confirm_with_duarouter(const net::Network& net, const std::vector<Route>& routes,
                                          const fs::path& work_dir, std::vector<std::string>& rejected) {
    if (routes.empty()) return {};
    fs::create_directories(work_dir);
    fs::path trips = work_dir / "candidates.trips.xml";
    fs::path out = work_dir / "candidates.rou.xml";
    std::ostringstream xml;
    xml << "<routes>\n";
    for (const auto& r : routes) {
        xml << "    <trip id=\"" << report::xml_escape(r.id) << "\" depart=\"0\" from=\""
            << report::xml_escape(r.edges.front()) << "\" to=\"" << report::xml_escape(r.edges.back()) << "\"";
        if (r.edges.size() > 2) xml << " via=\"" << report::xml_escape(join(r.edges, 1, r.edges.size() - 1)) << "\"";
        xml << "/>\n";
    }
    xml << "</routes>\n";
    write_file_atomic(trips, xml.str());
    auto run = sumo::run_tool("duarouter", {"-n", net.path().string(), "--route-files", trips.string(), "-o",
                                            out.string(), "--write-trips", "false", "--ignore-errors", "true",
                                            "--no-step-log", "true", "--alternatives-output",
                                            (work_dir / "candidates.alt.xml").string()});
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
            rejected.push_back(r.id + ": duarouter drives it differently (" + join(it->second, 0, it->second.size()) + ")");
        else
            kept.push_back(r);
    }
    return kept;
}

} // namespace

CandidateSet build_candidates(const net::Network& net, const movements::MovementTable& table,
                              const std::vector<movements::SiteJunction>& sites,
                              const CandidateOptions& options, const fs::path& work_dir) {
    CandidateSet set;
    set.corridor = find_corridor(net, table, sites, options);
    set.movement_paths = movement_paths(net, table, sites);
    auto routes = enumerate_routes(net, table, sites, set.corridor, options);
    if (options.endpoints == Endpoints::boundary) {
        EdgeGraph graph(net);
        SiteIndex index(graph, table, sites);
        std::unordered_set<std::string> blocked;
        for (const auto& g : index.groups) blocked.insert(g.begin(), g.end());
        FringePaths fringe(graph, blocked);
        std::set<std::vector<std::string>> seen;
        std::vector<Route> extended;
        for (const auto& r : routes) {
            auto edges = extend_to_fringe(graph, fringe, r.edges);
            if (!edges) {
                set.rejected.push_back(r.id + ": no loop-free way from/to the network's fringe");
                continue;
            }
            if (!seen.insert(*edges).second) continue;
            extended.push_back({"r" + std::to_string(extended.size()), std::move(*edges)});
        }
        routes = std::move(extended);
    }
    set.routes = confirm_with_duarouter(net, routes, work_dir, set.rejected);

    auto carried = route_movements(set.routes, set.movement_paths);
    std::vector<char> served(table.rows.size(), 0);
    for (const auto& rows : carried)
        for (size_t m : rows) served[m] = 1;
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

} // namespace crossroads::demand
