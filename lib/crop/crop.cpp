#include "crop/crop.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "demand/graph.hpp"
#include "sumo/tools.hpp"

#include <unistd.h>
#include <algorithm>
#include <map>

namespace crossroads::crop {
namespace fs = std::filesystem;

namespace {
// Normal edges of the other legs at a junction (incoming and outgoing), passenger cars only.
std::vector<std::string> legs_of(const net::Network& net, const net::Junction& j) {
    std::vector<std::string> out;
    for (const auto* list : {&j.incoming_edges, &j.outgoing_edges})
        for (const auto& e : *list)
            if (const auto* edge = net.find_edge(e); edge && edge->allows_passenger()) out.push_back(e);
    return out;
}

// Follows a side street from `edge` away from the corridor: upstream (towards where traffic
// comes from) or downstream, through plain nodes, up to `max_length`.
// The edge that continues `e` straight on (connection dir 's') at its end or, upstream, the
// edge that leads straight into it.
const net::Edge* straight(const net::Network& net, const net::Edge& e, bool upstream) {
    if (!upstream) {
        for (const auto* c : net.connections_from(e.id))
            if (c->dir == 's') return net.find_edge(c->to);
        return nullptr;
    }
    const auto* j = net.find_junction(e.from);
    for (const auto& id : j ? j->incoming_edges : std::vector<std::string>{})
        for (const auto* c : net.connections_from(id))
            if (c->to == e.id && c->dir == 's') return net.find_edge(id);
    return nullptr;
}

void follow(const net::Network& net, const std::string& edge, bool upstream, const CropOptions& options,
            const std::set<std::string>& sites, std::set<std::string>& kept) {
    const auto* e = net.find_edge(edge);
    double length = e ? e->length() : 0;
    while (e && length < std::max(options.max_side_length, options.min_entry_length)) {
        const std::string& node = upstream ? e->from : e->to;
        if (sites.count(node)) return;
        const net::Edge* next = nullptr;
        if (net::is_plain_node(net, node)) {
            if (length >= options.max_side_length) return;
            next = net::continuation_through_plain_node(net, *e, upstream);
        } else {
            if (length >= options.min_entry_length) return;  // the side street reached its first junction
            next = straight(net, *e, upstream);
            if (next && !next->allows_passenger()) next = nullptr;
        }
        if (!next || kept.count(next->id)) return;
        kept.insert(next->id);
        length += next->length();
        e = next;
    }
}
}  // namespace

CropResult corridor_edges(const net::Network& net, const movements::MovementTable& movements,
                          const CropOptions& options) {
    CropResult r;
    std::set<std::string> sites;
    for (const auto& m : movements.rows) {
        sites.insert(m.junction);
        r.kept.insert(m.from_edge);
        r.kept.insert(m.to_edge);
    }
    // Shortest paths between counted junctions (the demand module's one Dijkstra, on its edge
    // graph), never through a third one.
    std::set<std::string> link_junctions;
    demand::EdgeGraph graph(net);
    demand::SearchOptions search;
    search.limit = options.max_link_length;
    search.expand = [&](size_t x) { return !sites.count(graph.edge(x).to); };
    for (const auto& a : sites) {
        const auto* ja = net.find_junction(a);
        if (!ja) continue;
        std::vector<size_t> starts;
        for (const auto& e : ja->outgoing_edges)
            if (auto i = graph.index(e)) starts.push_back(*i);
        auto paths = demand::shortest_paths(graph, starts, search);
        std::map<std::string, size_t> nearest;  // per counted junction reached, the edge entering it first
        for (size_t x = 0; x < graph.size(); ++x) {
            const std::string& to = graph.edge(x).to;
            if (!paths.reached(x) || paths.dist[x] > options.max_link_length || !sites.count(to) || to == a) continue;
            auto it = nearest.find(to);
            if (it == nearest.end() || paths.dist[x] < paths.dist[it->second]) nearest[to] = x;
        }
        for (const auto& [to, x] : nearest) {
            ++r.links;
            for (size_t e : paths.path(x)) {
                r.kept.insert(graph.id(e));
                if (graph.edge(e).from != a) link_junctions.insert(graph.edge(e).from);
            }
        }
    }
    // Side streets and ramps to their first junction.
    for (const auto& m : movements.rows) {
        follow(net, m.from_edge, true, options, sites, r.kept);
        follow(net, m.to_edge, false, options, sites, r.kept);
    }
    // Entry/exit stubs at the uncounted junctions on the links.
    if (options.stubs)
        for (const auto& id : link_junctions) {
            const auto* j = net.find_junction(id);
            if (!j) continue;
            for (const auto& e : legs_of(net, *j))
                if (r.kept.insert(e).second) r.stubs.insert(e);
        }
    return r;
}

CropResult crop_to_corridor(const net::Network& net, const movements::MovementTable& movements, const fs::path& out_net,
                            const CropOptions& options) {
    auto r = corridor_edges(net, movements, options);
    std::string list;
    for (const auto& e : r.kept) list += e + "\n";
    fs::path list_file = out_net.parent_path() / (".crop-edges-" + std::to_string(getpid()) + ".txt");
    write_file_atomic(list_file, list);
    fs::path tmp_net = out_net.parent_path() / (".crop-" + std::to_string(getpid()) + ".net.xml");
    try {
        sumo::run_tool("netconvert", {"--sumo-net-file", net.path().string(), "--keep-edges.input-file",
                                      list_file.string(), "--output-file", tmp_net.string(), "--no-warnings", "true"});
    } catch (...) {
        fs::remove(list_file);
        fs::remove(tmp_net);
        throw;
    }
    fs::remove(list_file);
    fs::rename(tmp_net, out_net);
    return r;
}

}  // namespace crossroads::crop
