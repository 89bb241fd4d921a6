#pragma once
// Counting turning movements in a running simulation. SUMO 1.15 has no turning-count output,
// so the counter follows each vehicle along its route: a vehicle whose route index moves from
// edge A to edge B made movement A -> B. It is counted at the moment it left A (its first step
// on a junction's internal lane: it crossed A's stop line), which is where a camera counts it.
// The route index, not the road a vehicle is seen on, drives the count because a vehicle can
// cross an edge shorter than one step's travel without ever being on it at a step (OSM splits
// roads into 5-10 m edges next to junctions; at 13 m/s such an edge is skipped most of the
// time): edges passed between two steps are left at that step. A site whose movement spans two
// junctions (A and B not adjacent) is counted when the vehicle reaches B having left A at most
// `max_edges_between` normal edges and `max_seconds_between` seconds before.
#include "geh/geh.hpp"

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace crossroads::net {
class Network;
}

namespace crossroads::geh {

struct CountedMovement {
    std::string from_edge;
    std::string to_edge;
    int max_edges_between = 0;  // normal edges allowed between from_edge and to_edge
};

// The movements of a table with the gap each needs in `net`: 0 when a connection joins the two
// edges, otherwise the fewest normal edges between them (searched up to 3). Throws InputError
// naming `movements_file` when an edge is not in the net or to_edge cannot be reached.
std::vector<CountedMovement> counted_movements(const net::Network& net, const movements::MovementTable& movements,
                                               const std::string& movements_file);

class MovementCounter {
public:
    MovementCounter(const std::vector<CountedMovement>& movements, std::vector<counts::Interval> intervals,
                    double max_seconds_between = 300);

    using Route = std::shared_ptr<const std::vector<std::string>>;
    // Where a vehicle is at a step: its road (a normal or internal edge id; empty while
    // teleporting) and the index in its route of the last normal edge it reached.
    struct Position {
        std::string road;
        int route_index = 0;
    };

    // A vehicle entered the simulation on `route` (so observe_all sees it). A vehicle that
    // departs again under a known id starts afresh.
    void departed(const std::string& vehicle, Route route);
    // The vehicle is at `position` at `time`; a vehicle that has not departed is ignored.
    void observe(const std::string& vehicle, const Position& position, double time);
    // The vehicle reached the end of its route (SUMO's arrived list): the edges it had not been
    // seen leaving are left now, and its state is dropped. A route often ends on a short edge
    // (a driveway, a service road cut at the polygon) that the vehicle reaches and leaves within
    // one step, from the junction; before, such a vehicle's last movement was never counted
    // (Chattanooga 0416: 3 of 21 veh/h into a 2 m service-road exit).
    void arrived(const std::string& vehicle, double time);
    // The vehicle left the simulation: drop its state.
    void forget(const std::string& vehicle);
    // Observes every vehicle the counter knows (departed and not forgotten), with its position
    // from `position_of(id)`: one hash lookup less per vehicle and step than observe().
    template <class PositionOf>
    void observe_all(PositionOf&& position_of, double time) {
        m_now = time;
        for (auto& [id, state] : m_vehicles) step(state, position_of(id), time);
    }

    const SimulatedCounts& counts() const { return m_counts; }
    double events() const { return m_events; }  // movements counted inside some interval

private:
    struct Passage {
        std::string edge;
        double exit_time;
    };
    struct VehicleState {
        Route route;
        int route_index = 0;           // route[route_index] is the last normal edge reached
        double left_at = -1;           // when it left route[route_index] (first step on an internal lane), or -1
        std::vector<Passage> history;  // normal edges left, most recent last
    };
    void step(VehicleState& state, const Position& position, double time);
    void entered(VehicleState& state, const std::string& edge);
    void record(const std::string& from, const std::string& to, double time);

    std::unordered_map<std::string, std::vector<std::pair<std::string, int>>> m_by_to;  // to -> (from, gap)
    std::vector<counts::Interval> m_intervals;
    double m_max_seconds;
    size_t m_history = 1;
    std::unordered_map<std::string, VehicleState> m_vehicles;
    SimulatedCounts m_counts;
    double m_events = 0;
    double m_now = 0;
};

}  // namespace crossroads::geh
