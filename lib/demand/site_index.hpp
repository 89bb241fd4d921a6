#pragma once
// The count sites as the corridor and candidate steps see them (internal to lib/demand).
#include "demand/graph.hpp"
#include "movements/movements.hpp"

#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace crossroads::demand {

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
              const std::vector<sites::SiteJunction>& sites);

    std::optional<size_t> of_junction(const std::string& junction) const {
        auto it = by_junction.find(junction);
        if (it == by_junction.end()) return std::nullopt;
        return it->second;
    }
    bool inside(size_t site, const net::Edge& e) const {
        return groups[site].count(e.from) && groups[site].count(e.to);
    }
};

// A junction with traffic lights.
bool is_signal(const net::Network& net, const std::string& junction);

}  // namespace crossroads::demand
