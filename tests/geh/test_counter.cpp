// Counting movements: on synthetic road sequences, and in a small SUMO run against a known
// number of vehicles.
#include "geh/counter.hpp"
#include "geh/simulate.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "net/network.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace crossroads;

namespace {
const counts::Interval first{0, 300}, second{300, 600};

geh::MovementCounter::Route route(std::vector<std::string> edges) {
    return std::make_shared<const std::vector<std::string>>(std::move(edges));
}

// One vehicle's steps: road and route index at each time.
struct Seen {
    std::string road;
    int index;
    double time;
};
void drive(geh::MovementCounter& c, const std::string& vehicle, const std::vector<Seen>& steps) {
    for (const auto& s : steps) c.observe(vehicle, {s.road, s.index}, s.time);
}
}  // namespace

TEST(Counter, CountsWhenTheVehicleLeavesTheApproach) {
    geh::MovementCounter c({{"A", "B", 0}, {"A", "C", 0}}, {first, second});
    // Leaves A at t=299 (first step on the internal lane), reaches B at 303: counted at 299.
    c.departed("v1", route({"A", "B"}));
    for (double t = 290; t < 299; ++t) c.observe("v1", {"A", 0}, t);
    drive(c, "v1", {{":J_0_0", 0, 299}, {":J_0_0", 0, 302}, {"B", 1, 303}, {"B", 1, 310}});
    // Without internal links: straight from A to C at 301.
    c.departed("v2", route({"A", "C"}));
    drive(c, "v2", {{"A", 0, 300}, {"C", 1, 301}});
    // Goes A -> D: not a counted movement.
    c.departed("v3", route({"A", "D"}));
    drive(c, "v3", {{"A", 0, 10}, {":J_2_0", 0, 11}, {"D", 1, 12}});
    // Not departed: ignored.
    drive(c, "v4", {{"A", 0, 10}, {"B", 1, 12}});
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", second), 0);
    EXPECT_DOUBLE_EQ(c.counts().get("A", "C", second), 1);
    EXPECT_DOUBLE_EQ(c.counts().get("A", "C", first), 0);
    EXPECT_DOUBLE_EQ(c.events(), 2);
}

TEST(Counter, CountsAnEdgeCrossedBetweenTwoSteps) {
    // B is 6 m long: the vehicle is on A's junction at 10, on B's junction at 11 and on C at 12,
    // never on B itself. A -> B counts when it left A (10), B -> C when it left B (11).
    geh::MovementCounter c({{"A", "B", 0}, {"B", "C", 0}}, {first});
    c.departed("v", route({"A", "B", "C"}));
    drive(c, "v", {{"A", 0, 9}, {":J1_0_0", 0, 10}, {":J2_0_0", 1, 11}, {"C", 2, 12}});
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
    EXPECT_DOUBLE_EQ(c.counts().get("B", "C", first), 1);
    // Straight from A to C between two steps (no internal lane seen): both at that step.
    geh::MovementCounter jump({{"A", "B", 0}, {"B", "C", 0}}, {first, second});
    jump.departed("w", route({"A", "B", "C"}));
    drive(jump, "w", {{"A", 0, 299}, {"C", 2, 300}});
    EXPECT_DOUBLE_EQ(jump.counts().get("A", "B", second), 1);
    EXPECT_DOUBLE_EQ(jump.counts().get("B", "C", second), 1);
    EXPECT_DOUBLE_EQ(jump.counts().get("A", "B", first), 0);
}

TEST(Counter, MovementAcrossTwoJunctions) {
    // A site whose movement spans two junctions: A -> X -> B, X not counted.
    geh::MovementCounter c({{"A", "B", 1}, {"X", "B", 0}}, {first}, 60);
    c.departed("v", route({"A", "X", "B"}));
    drive(c, "v", {{"A", 0, 1}, {":J1_0", 0, 5}, {"X", 1, 7}, {":J2_0", 1, 9}, {"B", 2, 10}});
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);  // counted at 5, when it left A
    EXPECT_DOUBLE_EQ(c.counts().get("X", "B", first), 1);
    // A gap of 1 edge does not admit two edges between A and B.
    geh::MovementCounter strict({{"A", "B", 1}}, {first});
    strict.departed("v", route({"A", "X", "Y", "B"}));
    drive(strict, "v", {{"A", 0, 1}, {"X", 1, 5}, {"Y", 2, 7}, {"B", 3, 10}});
    EXPECT_DOUBLE_EQ(strict.counts().get("A", "B", first), 0);
    // Too long between leaving A and reaching B (more than 60 s): not this movement.
    geh::MovementCounter slow({{"A", "B", 1}}, {first}, 60);
    slow.departed("v", route({"A", "X", "B"}));
    drive(slow, "v", {{"A", 0, 1}, {"X", 1, 5}, {"B", 2, 100}});
    EXPECT_DOUBLE_EQ(slow.counts().get("A", "B", first), 0);
}

TEST(Counter, TeleportKeepsStateAndForgetDropsIt) {
    geh::MovementCounter c({{"A", "B", 0}}, {first});
    c.departed("v", route({"A", "B"}));
    drive(c, "v", {{"A", 0, 1}, {"", 0, 2}, {"B", 1, 3}});  // teleporting at 2
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
    c.departed("w", route({"A", "B"}));
    drive(c, "w", {{"A", 0, 4}});
    c.forget("w");
    drive(c, "w", {{"B", 1, 5}});  // forgotten: no longer followed
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
    // Departing again under the same id starts afresh, at the new route's start.
    c.departed("w", route({"B", "A"}));
    drive(c, "w", {{"B", 0, 6}, {"A", 1, 7}});
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
}

TEST(Counter, GapsFromTheNetwork) {
    auto net = net::Network::load(test::fixture_net("cross"));
    movements::MovementTable t;
    t.rows.push_back({"X", "C", "NB", 'T', "S2C", "C2N", 's', 0});
    t.rows.push_back({"X", "C", "NB", 'T', "S2C", "C2N", 's', 0});  // the same edge pair once only
    auto m = geh::counted_movements(net, t, "movements.csv");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].max_edges_between, 0);
    movements::MovementTable bad;
    bad.rows.push_back({"X", "C", "NB", 'T', "S2C", "NOPE", 's', 0});
    try {
        geh::counted_movements(net, bad, "movements.csv");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.field(), "to_edge");
    }
}

TEST(Counter, CountsASmallSimulationExactly) {
    // 10 vehicles south->north and 4 west->south in the first 5 minutes, 6 south->north in the
    // next 5, all departing early enough to clear the signal inside their interval.
    auto dir = test::scratch_dir("calib_counter_sim");
    std::vector<std::pair<int, std::string>> vehicles;
    for (int j = 0; j < 10; ++j)
        vehicles.emplace_back(j * 15, "<vehicle id=\"a" + std::to_string(j) + "\" route=\"sn\"");
    for (int j = 0; j < 4; ++j)
        vehicles.emplace_back(5 + j * 30, "<vehicle id=\"b" + std::to_string(j) + "\" route=\"ws\"");
    for (int j = 0; j < 6; ++j)
        vehicles.emplace_back(300 + j * 20, "<vehicle id=\"c" + std::to_string(j) + "\" route=\"sn\"");
    std::sort(vehicles.begin(), vehicles.end());
    std::string routes = "<routes>\n<route id=\"sn\" edges=\"S2C C2N\"/>\n<route id=\"ws\" edges=\"W2C C2S\"/>\n";
    for (const auto& [depart, head] : vehicles) routes += head + " depart=\"" + std::to_string(depart) + "\"/>\n";
    routes += "</routes>\n";
    write_file_atomic(dir / "r.rou.xml", routes);
    sumo::SimulationConfig config;
    config.net_file = test::fixture_net("cross");
    config.route_files = {dir / "r.rou.xml"};
    config.begin = 0;
    config.end = 600;
    std::vector<geh::CountedMovement> moves{{"S2C", "C2N", 0}, {"W2C", "C2S", 0}, {"E2C", "C2W", 0}};
    auto run = geh::simulate(config, moves, {first, second}, dir / "stats.xml");
    EXPECT_DOUBLE_EQ(run.counts.get("S2C", "C2N", first), 10);
    EXPECT_DOUBLE_EQ(run.counts.get("S2C", "C2N", second), 6);
    EXPECT_DOUBLE_EQ(run.counts.get("W2C", "C2S", first), 4);
    EXPECT_DOUBLE_EQ(run.counts.get("W2C", "C2S", second), 0);
    EXPECT_DOUBLE_EQ(run.counts.get("E2C", "C2W", first), 0);
    EXPECT_EQ(run.stats.loaded, 20);
    EXPECT_EQ(run.stats.inserted, 20);
    EXPECT_EQ(run.stats.backlog, 0);
    EXPECT_EQ(run.stats.teleports, 0);
    EXPECT_EQ(run.stats.arrived, 20);
    EXPECT_NEAR(run.stats.mean_route_length, 400, 30);  // two 200 m edges, less the junction
}

TEST(Counter, ARouteEndingOnAnEdgeLeftWithinAStepCountsItsLastMovement) {
    // B is 2 m long and the route ends there: the vehicle is on A's junction at 10 and arrived
    // at 11, never seen on B. A -> B counts when it left A (10).
    geh::MovementCounter c({{"A", "B", 0}}, {first});
    c.departed("v", route({"A", "B"}));
    drive(c, "v", {{"A", 0, 9}, {":J_0_0", 0, 10}});
    c.arrived("v", 11);
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
    drive(c, "v", {{"B", 1, 12}});  // dropped: not counted again
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 1);
    // Arriving on the last edge after being seen there counts once, as before.
    c.departed("w", route({"A", "B"}));
    drive(c, "w", {{"A", 0, 20}, {":J_0_0", 0, 21}, {"B", 1, 22}});
    c.arrived("w", 23);
    EXPECT_DOUBLE_EQ(c.counts().get("A", "B", first), 2);
    EXPECT_DOUBLE_EQ(c.events(), 2);
}
