#include "geh/counter.hpp"

#include "core/errors.hpp"
#include "net/network.hpp"

#include <algorithm>
#include <set>

namespace crossroads::geh {

namespace {
constexpr int max_search_gap = 3;

// Fewest normal edges between `from` and `to` along connections, or -1 beyond max_search_gap.
int gap_between(const net::Network& net, const std::string& from, const std::string& to) {
    std::vector<std::string> frontier{from};
    std::set<std::string> seen{from};
    for (int depth = 0; depth <= max_search_gap; ++depth) {
        std::vector<std::string> next;
        for (const auto& edge : frontier)
            for (const auto* c : net.connections_from(edge)) {
                if (c->to == to) return depth;
                if (seen.insert(c->to).second) next.push_back(c->to);
            }
        frontier = std::move(next);
    }
    return -1;
}
}  // namespace

std::vector<CountedMovement> counted_movements(const net::Network& net, const movements::MovementTable& movements,
                                               const std::string& movements_file) {
    std::vector<CountedMovement> out;
    std::set<std::pair<std::string, std::string>> done;
    long line = 1;  // movements.csv has a header, then one row per movement in table order
    for (const auto& m : movements.rows) {
        ++line;
        if (!done.insert({m.from_edge, m.to_edge}).second) continue;
        for (const auto* field : {&m.from_edge, &m.to_edge})
            if (!net.find_edge(*field))
                throw InputError(movements_file, line, field == &m.from_edge ? "from_edge" : "to_edge",
                                 "edge '" + *field + "' is not in the network " + net.path().string());
        int gap = gap_between(net, m.from_edge, m.to_edge);
        if (gap < 0)
            throw InputError(movements_file, line, "to_edge",
                             "'" + m.to_edge + "' cannot be reached from '" + m.from_edge + "' within " +
                                 std::to_string(max_search_gap) + " edges");
        out.push_back({m.from_edge, m.to_edge, gap});
    }
    return out;
}

MovementCounter::MovementCounter(const std::vector<CountedMovement>& movements, std::vector<counts::Interval> intervals,
                                 double max_seconds_between)
    : m_intervals(std::move(intervals)), m_max_seconds(max_seconds_between) {
    std::sort(m_intervals.begin(), m_intervals.end());
    for (const auto& m : movements) {
        m_by_to[m.to_edge].emplace_back(m.from_edge, m.max_edges_between);
        m_history = std::max(m_history, static_cast<size_t>(m.max_edges_between) + 1);
        auto& bins = m_counts.counts[{m.from_edge, m.to_edge}];
        for (const auto& i : m_intervals) bins[i] = 0;
    }
}

void MovementCounter::departed(const std::string& vehicle, Route route) {
    VehicleState& state = m_vehicles[vehicle];
    state = VehicleState{};
    state.route = std::move(route);
}

void MovementCounter::observe(const std::string& vehicle, const Position& position, double time) {
    m_now = time;
    auto it = m_vehicles.find(vehicle);
    if (it != m_vehicles.end()) step(it->second, position, time);
}

void MovementCounter::step(VehicleState& state, const Position& position, double time) {
    if (position.road.empty() || !state.route) return;  // teleporting: keep the state
    const auto& route = *state.route;
    bool internal = position.road[0] == ':';
    int index = std::min(position.route_index, static_cast<int>(route.size()) - 1);
    if (index > state.route_index) {
        // Every edge from route[route_index] up to the one before route[index] was left by now;
        // the first at its recorded stop-line time if the vehicle was seen on the junction.
        for (int k = state.route_index; k < index; ++k) {
            double exit = (k == state.route_index && state.left_at >= 0) ? state.left_at : time;
            state.history.push_back({route[static_cast<size_t>(k)], exit});
            if (state.history.size() > m_history) state.history.erase(state.history.begin());
            entered(state, route[static_cast<size_t>(k) + 1]);
        }
        state.route_index = index;
        state.left_at = internal ? time : -1;
    } else if (internal && state.left_at < 0) {
        state.left_at = time;  // the first step past the stop line of route[route_index]
    }
}

void MovementCounter::entered(VehicleState& state, const std::string& edge) {
    auto it = m_by_to.find(edge);
    if (it == m_by_to.end()) return;
    for (const auto& [from, gap] : it->second) {
        // history.back() is the edge just left (gap 0); further back are earlier edges.
        int n = static_cast<int>(state.history.size());
        for (int k = 0; k <= gap && k < n; ++k) {
            const auto& p = state.history[n - 1 - k];
            if (p.edge == from && m_now - p.exit_time <= m_max_seconds) {
                record(from, edge, p.exit_time);
                break;
            }
        }
    }
}

void MovementCounter::record(const std::string& from, const std::string& to, double time) {
    auto& bins = m_counts.counts[{from, to}];
    bool counted = false;
    for (const auto& i : m_intervals)
        if (time >= i.begin && time < i.end) {
            bins[i] += 1;
            counted = true;
        }
    m_events += counted;
}

void MovementCounter::arrived(const std::string& vehicle, double time) {
    auto it = m_vehicles.find(vehicle);
    if (it == m_vehicles.end()) return;
    VehicleState& state = it->second;
    if (state.route && !state.route->empty()) {
        m_now = time;
        // on its last edge, as SUMO has it when it removes the vehicle there
        step(state, {state.route->back(), static_cast<int>(state.route->size()) - 1}, time);
    }
    m_vehicles.erase(it);
}

void MovementCounter::forget(const std::string& vehicle) {
    m_vehicles.erase(vehicle);
}

}  // namespace crossroads::geh
