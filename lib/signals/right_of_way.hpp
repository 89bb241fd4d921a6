#pragma once
// The main road's right of way at the corridor's uncounted junctions. netconvert picks a priority
// junction's major road by edge priority, then speed, then lanes; a net made without a type map
// (every edge priority -1) can make a one-lane side street with a higher speed limit the major
// road, so the corridor's through traffic yields to a driveway. Chattanooga's netconvert net
// (chatt_netconvert_from_osm.net.xml) does this at four of the junctions between its signals,
// and there every queue of the evening peak reached back into the signal upstream (2,211
// vehicles never inserted; 540 once the main road had the right of way). The counts say which
// road carries the corridor; where the map's right of way says otherwise, the main road's edges
// at that junction are given a priority above the side streets' (netconvert edge patch), and a
// right-before-left junction becomes a priority junction.
#include "net/network.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <unordered_set>
#include <vector>

namespace crossroads::signals {

// A junction of the main road, not counted, where the main road yields to a side street.
struct MainRoadYield {
    std::string junction;
    std::string type;                     // the junction's type in the map
    std::vector<std::string> main_edges;  // the main road's edges there (in and out)
    std::vector<std::string> yields_to;   // the side streets' incoming edges it yields to
};

struct PriorityChange {
    int before = 0;
    int after = 0;
};

struct RightOfWayPlan {
    std::vector<MainRoadYield> yields;
    std::map<std::string, PriorityChange> edge_priority;  // each main-road edge raised, by id
    std::vector<std::string> priority_junctions;          // right-before-left junctions made priority junctions
    bool empty() const { return yields.empty(); }
};

// The junctions, outside `counted` (junction ids) and without a traffic light, where a link from
// one `main_road` edge to another (not a U-turn) yields to a link from an edge off the main road
// (at a priority junction only one with fewer lanes than the link's own edge, since a side road
// as wide may be the bigger road; at a right-before-left junction any); and the priorities that
// give the main road the right of way there: one above the highest priority of the junction's
// other edges, never lower than an edge has.
RightOfWayPlan plan_main_road_priority(const net::Network& net, const std::unordered_set<std::string>& main_road,
                                       const std::unordered_set<std::string>& counted);

// Writes `net` with the plan applied to `out_net` (netconvert; edge and junction ids kept).
void apply_right_of_way(const net::Network& net, const RightOfWayPlan& plan, const std::filesystem::path& out_net);

}  // namespace crossroads::signals
