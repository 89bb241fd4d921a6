#include "signals/right_of_way.hpp"

#include "signals/lanes.hpp"
#include "signals/lights.hpp"

#include "sumo/xml.hpp"

#include <algorithm>
#include <limits>
#include <set>

namespace crossroads::signals {

namespace {

// Junction types whose right of way comes from edge priorities or from the side a road joins;
// lights, all-way stops and zippers treat every road alike and are left as the map has them.
bool yields_by_rule(const std::string& type) {
    return type == "priority" || type == "priority_stop" || type == "right_before_left" || type == "left_before_right";
}

size_t lane_count(const net::Network& net, const std::string& edge) {
    const net::Edge* e = net.find_edge(edge);
    return e ? e->lanes.size() : 0;
}

bool by_side(const std::string& type) {
    return type == "right_before_left" || type == "left_before_right";
}

// The side streets' incoming edges that some main-road link through `junction` yields to. At a
// priority junction only those with fewer lanes than the main road's edge the link comes from:
// a side road as wide as the main road may be the bigger road of the two (the corridor's
// extension can end at a highway it meets without a light), so the map's right of way stays
// there. A right-before-left junction treats every road alike, whatever its width.
std::vector<std::string> main_road_yields_to(const net::Network& net, const net::Junction& junction,
                                             const std::unordered_set<std::string>& main_road) {
    auto links = net.junction_links(junction.id);
    std::set<std::string> side;
    for (const auto& link : links) {
        const net::Connection& c = *link.connection;
        if (link.request < 0 || c.dir == 't' || !main_road.count(c.from) || !main_road.count(c.to)) continue;
        for (const auto& other : links) {
            const std::string& from = other.connection->from;
            bool narrower = by_side(junction.type) || lane_count(net, from) < lane_count(net, c.from);
            if (other.request >= 0 && !main_road.count(from) && narrower &&
                junction.yields(link.request, other.request))
                side.insert(from);
        }
    }
    return {side.begin(), side.end()};
}

}  // namespace

RightOfWayPlan plan_main_road_priority(const net::Network& net, const std::unordered_set<std::string>& main_road,
                                       const std::unordered_set<std::string>& counted) {
    // Only a junction a main-road edge ends at can have a main-road link; the others (a city map
    // has thousands) are not looked at. The plan keeps the net's junction order.
    std::unordered_set<std::string> reached;
    for (const auto& id : main_road)
        if (const net::Edge* edge = net.find_edge(id)) reached.insert(edge->to);
    RightOfWayPlan plan;
    for (const auto& junction : net.junctions()) {
        if (!reached.count(junction.id) || counted.count(junction.id) || !yields_by_rule(junction.type) ||
            has_light(net, junction.id))
            continue;
        auto yields_to = main_road_yields_to(net, junction, main_road);
        if (yields_to.empty()) continue;
        MainRoadYield y{junction.id, junction.type, {}, std::move(yields_to)};
        int side_priority = std::numeric_limits<int>::min();
        for (const auto* edges : {&junction.incoming_edges, &junction.outgoing_edges})
            for (const auto& id : *edges) {
                const net::Edge* edge = net.find_edge(id);
                if (!edge) continue;
                if (main_road.count(id))
                    y.main_edges.push_back(id);
                else
                    side_priority = std::max(side_priority, edge->priority);
            }
        for (const auto& id : y.main_edges) {
            int current = net.find_edge(id)->priority;
            auto [it, added] = plan.edge_priority.emplace(id, PriorityChange{current, current});
            it->second.after = std::max(it->second.after, side_priority + 1);
        }
        if (by_side(junction.type)) plan.priority_junctions.push_back(junction.id);
        plan.yields.push_back(std::move(y));
    }
    // an edge already above every side street at its junctions needs no patch
    for (auto it = plan.edge_priority.begin(); it != plan.edge_priority.end();)
        it = it->second.after > it->second.before ? std::next(it) : plan.edge_priority.erase(it);
    return plan;
}

void apply_right_of_way(const net::Network& net, const RightOfWayPlan& plan, const std::filesystem::path& out_net) {
    std::vector<NetworkPatch> patches;
    sumo::XmlWriter edges("edges");
    for (const auto& [id, change] : plan.edge_priority)
        edges.add("edge", {{"id", id}, {"priority", std::to_string(change.after)}});
    patches.push_back({"main-road-priority", "--edge-files", edges.text()});
    if (!plan.priority_junctions.empty()) {
        sumo::XmlWriter nodes("nodes");
        for (const auto& id : plan.priority_junctions) nodes.add("node", {{"id", id}, {"type", "priority"}});
        patches.push_back({"main-road-priority", "--node-files", nodes.text()});
    }
    rewrite_network(net.path(), {}, out_net, patches);
}

}  // namespace crossroads::signals
