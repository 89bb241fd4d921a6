#pragma once
// Collisions you can trust (policy-runner.md "Collisions"): every collision SUMO reports is
// classified by where it happened and by the two links the vehicles were on, read from the net's
// <request foes=...> rows, so that a crash between conflicting streams is told apart from a
// rear-end on a lane or an overlap of two vehicles on links that do not cross.
#include "net/network.hpp"

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace crossroads::eval {

enum class CollisionClass {
    foe_links,       // inside a junction, the two vehicles on links the junction's request makes foes
    junction_other,  // inside a junction otherwise (the same link, links that are not foes, or a
                     // vehicle whose front has already left the junction)
    lane,            // on a normal lane (rear-end or lane change)
};
const char* collision_class_name(CollisionClass c);  // "foe-links", "junction-other", "lane"
std::optional<CollisionClass> parse_collision_class(const std::string& text);

// One collision event: a pair of vehicles, from the first step SUMO reports it (with
// --collision.action warn the vehicles drive on and SUMO reports the pair again every step
// they overlap; the runner counts the pair once).
struct CollisionRow {
    std::string policy;
    double rv_rate = 0;
    long seed = 0;
    long step = 0;
    std::string collider;
    std::string victim;
    std::string type;           // SUMO's collision type (collision, frontal, junction, ...)
    std::string lane;           // the lane SUMO reports it on
    std::string junction;       // the junction it happened in, empty on a lane
    std::string collider_lane;  // each vehicle's lane at that step
    std::string victim_lane;
    double collider_speed = 0;  // m/s: two standing vehicles overlap where they wait, they do not crash
    double victim_speed = 0;
    int collider_link = -1;  // request index of each vehicle's link in `junction`, -1 if not on one
    int victim_link = -1;
    bool foes = false;
    CollisionClass cls = CollisionClass::lane;
};

class CollisionClassifier {
public:
    explicit CollisionClassifier(const net::Network& net);
    // Fills junction, links, foes and cls of `row` from its lane, collider_lane and victim_lane.
    void classify(CollisionRow& row) const;

private:
    struct LinkOf {
        const net::Junction* junction = nullptr;
        int request = -1;
    };
    const LinkOf* link_of(const std::string& lane) const;
    std::unordered_map<std::string, LinkOf> m_links;  // internal lane -> its link
};

}  // namespace crossroads::eval
