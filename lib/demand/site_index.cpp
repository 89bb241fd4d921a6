#include "demand/site_index.hpp"

#include "demand/candidates.hpp"

#include <algorithm>
#include <queue>

namespace crossroads::demand {

namespace {

// Breadth-first through the candidate group's own edges: the short internal path of a divided
// road crossing, or the direct connection.
std::vector<size_t> find_path(const EdgeGraph& graph, const movements::MappedMovement& row,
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

}  // namespace

SiteIndex::SiteIndex(const EdgeGraph& graph, const movements::MovementTable& table,
                     const std::vector<sites::SiteJunction>& sites) {
    auto all = sites;
    for (const auto& row : table.rows) {
        bool known = std::any_of(all.begin(), all.end(),
                                 [&](const sites::SiteJunction& s) { return s.intersection == row.intersection; });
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

bool is_signal(const net::Network& net, const std::string& junction) {
    const net::Junction* j = net.find_junction(junction);
    return j && j->type.rfind("traffic_light", 0) == 0;
}

}  // namespace crossroads::demand
