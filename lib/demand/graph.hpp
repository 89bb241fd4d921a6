#pragma once
// The drivable edge graph of a network (normal edges a passenger car may use, linked by their
// connections), shared by the corridor, candidate enumeration, boundary extension, the movement
// fallbacks, the jtrrouter baseline and the corridor crop, so that "which edge follows which" is
// decided in one place, and the one shortest-path search they all use.
#include "net/network.hpp"

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace crossroads::demand {

class EdgeGraph {
public:
    explicit EdgeGraph(const net::Network& net);

    size_t size() const { return m_edges.size(); }
    std::optional<size_t> index(const std::string& id) const;
    const net::Edge& edge(size_t i) const { return *m_edges[i]; }
    const std::string& id(size_t i) const { return m_edges[i]->id; }
    const std::vector<size_t>& successors(size_t i) const { return m_succ[i]; }
    const std::vector<size_t>& predecessors(size_t i) const { return m_pred[i]; }
    // The connection's dir from a to b ('s', 'l', 'r', 't', ...), or 0 when they are not linked.
    char dir(size_t a, size_t b) const;
    // b leads straight back to where a came from (a turnaround on the same road).
    bool is_reverse(size_t a, size_t b) const { return edge(a).to == edge(b).from && edge(a).from == edge(b).to; }
    // Successors and predecessors without the turnaround.
    std::vector<size_t> onward(size_t i) const;
    std::vector<size_t> backward(size_t i) const;

private:
    std::vector<const net::Edge*> m_edges;
    std::unordered_map<std::string, size_t> m_index;
    std::vector<std::vector<size_t>> m_succ;
    std::vector<std::vector<size_t>> m_pred;
    std::vector<std::unordered_map<size_t, char>> m_dir;
};

// Shortest paths by length (Dijkstra on edges). A path's length is the sum of its edges, its
// first edge included, so paths from several start edges compare fairly.
struct SearchOptions {
    bool backward = false;     // follow predecessors: the paths found lead *to* the start edges
    bool turnarounds = false;  // also use the turnaround onto the same road's other direction
    double limit = std::numeric_limits<double>::infinity();  // no path longer than this is extended
    // Whether the search goes on from an edge it has reached (default: always). An edge that
    // is not expanded is still reached: it can end a path.
    std::function<bool(size_t)> expand;
    // Whether the search may go from edge a on to edge b, in driving order (default: always).
    std::function<bool(size_t, size_t)> step;
};

struct ShortestPaths {
    std::vector<double> dist;  // infinity where not reached
    std::vector<long> parent;  // the edge before on the path, -1 for a start edge or not reached
    bool reached(size_t e) const { return dist[e] < std::numeric_limits<double>::infinity(); }
    // The path from a start edge to e (backward search: from e to a start edge), in driving
    // order; empty when e was not reached.
    std::vector<size_t> path(size_t e) const;
    bool backward = false;
};

ShortestPaths shortest_paths(const EdgeGraph& graph, const std::vector<size_t>& starts,
                             const SearchOptions& options = {});

}  // namespace crossroads::demand
