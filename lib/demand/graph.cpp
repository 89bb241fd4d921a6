#include "demand/graph.hpp"

#include <algorithm>
#include <queue>

namespace crossroads::demand {

EdgeGraph::EdgeGraph(const net::Network& net) {
    for (const auto& e : net.edges()) {
        if (e.function != net::EdgeFunction::normal || !e.allows_passenger()) continue;
        m_index.emplace(e.id, m_edges.size());
        m_edges.push_back(&e);
    }
    m_succ.resize(m_edges.size());
    m_pred.resize(m_edges.size());
    m_dir.resize(m_edges.size());
    for (size_t i = 0; i < m_edges.size(); ++i) {
        const net::Edge& from = *m_edges[i];
        for (const net::Connection* c : net.connections_from(from.id)) {
            auto j = index(c->to);
            if (!j) continue;
            // A car needs both lanes of the connection: a bus or bike lane does not link two roads.
            const net::Edge& to = *m_edges[*j];
            auto lane_ok = [](const net::Edge& e, int lane) {
                return lane >= 0 && static_cast<size_t>(lane) < e.lanes.size() && e.lanes[lane].allows_passenger();
            };
            if (!lane_ok(from, c->from_lane) || !lane_ok(to, c->to_lane)) continue;
            if (m_dir[i].emplace(*j, c->dir).second) {
                m_succ[i].push_back(*j);
                m_pred[*j].push_back(i);
            }
        }
    }
}

std::optional<size_t> EdgeGraph::index(const std::string& id) const {
    auto it = m_index.find(id);
    if (it == m_index.end()) return std::nullopt;
    return it->second;
}

char EdgeGraph::dir(size_t a, size_t b) const {
    auto it = m_dir[a].find(b);
    return it == m_dir[a].end() ? 0 : it->second;
}

std::vector<size_t> EdgeGraph::onward(size_t i) const {
    std::vector<size_t> out;
    for (size_t j : m_succ[i])
        if (!is_reverse(i, j)) out.push_back(j);
    return out;
}

std::vector<size_t> EdgeGraph::backward(size_t i) const {
    std::vector<size_t> out;
    for (size_t j : m_pred[i])
        if (!is_reverse(j, i)) out.push_back(j);
    return out;
}

std::vector<size_t> ShortestPaths::path(size_t e) const {
    std::vector<size_t> out;
    if (!reached(e)) return out;
    for (long x = static_cast<long>(e); x >= 0; x = parent[static_cast<size_t>(x)])
        out.push_back(static_cast<size_t>(x));
    if (!backward) std::reverse(out.begin(), out.end());
    return out;
}

ShortestPaths shortest_paths(const EdgeGraph& g, const std::vector<size_t>& starts, const SearchOptions& o) {
    ShortestPaths sp;
    sp.backward = o.backward;
    sp.dist.assign(g.size(), std::numeric_limits<double>::infinity());
    sp.parent.assign(g.size(), -1);
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    for (size_t s : starts) {
        sp.dist[s] = g.edge(s).length();
        heap.push({sp.dist[s], s});
    }
    while (!heap.empty()) {
        auto [d, x] = heap.top();
        heap.pop();
        if (d > sp.dist[x] || d > o.limit) continue;
        if (o.expand && !o.expand(x)) continue;
        const auto& next = o.turnarounds ? (o.backward ? g.predecessors(x) : g.successors(x))
                                         : (o.backward ? g.backward(x) : g.onward(x));
        for (size_t n : next) {
            if (o.step && !(o.backward ? o.step(n, x) : o.step(x, n))) continue;
            double nd = d + g.edge(n).length();
            if (nd < sp.dist[n]) {
                sp.dist[n] = nd;
                sp.parent[n] = static_cast<long>(x);
                heap.push({nd, n});
            }
        }
    }
    return sp;
}

}  // namespace crossroads::demand
