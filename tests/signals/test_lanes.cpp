// Stop-bar lanes from [Lanes] on the fixture cross (two lanes on every arm): the rows are read
// with their origin, approaches with more lanes in the timing are widened and laid out as the
// lane groups, the connections follow that layout, and bad values name file, line and column.
#include "signals/lanes.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <tuple>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {

fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / "signals" / name;
}

// cross-lanes.utdf.csv, INTID 7:
//   NB: L 0, T 1 shared with the left, R 1  -> 2 lanes (as the map): unchanged
//   SB: L 1, T 2 shared with the right      -> 3 lanes
//   EB: L 1, T 2, R 1                        -> 4 lanes
//   WB: L 1, T 1 shared with the right      -> 2 lanes: unchanged
struct Cross {
    net::Network net = net::Network::load(test::fixture_net("cross"));
    signals::Timing timing = signals::read_utdf(fixture("cross-lanes.utdf.csv"));
    std::vector<sites::SiteJunction> sites{{"site-c", "C", {}, "7"}};
    signals::LanePlan plan() const {
        return signals::plan_stop_bar_lanes(net, sites, timing, movements::classify_site);
    }
};

const signals::WidenedApproach* find(const signals::LanePlan& plan, const std::string& approach) {
    for (const auto& w : plan.approaches)
        if (w.approach == approach) return &w;
    return nullptr;
}

// The (from lane, to lane) pairs from `from` to `to`.
std::set<std::pair<int, int>> lane_pairs(const net::Network& net, const std::string& from, const std::string& to) {
    std::set<std::pair<int, int>> out;
    for (const auto* c : net.connections_from(from))
        if (c->to == to) out.insert({c->from_lane, c->to_lane});
    return out;
}

}  // namespace

TEST(Lanes, ReadsLanesSharedAndStorageWithTheirOrigin) {
    Cross cross;
    const signals::Intersection* in = cross.timing.find("7");
    ASSERT_NE(in, nullptr);
    const auto& eb_left = in->lane_counts.at("EBL");
    EXPECT_EQ(eb_left.lanes, 1);
    EXPECT_DOUBLE_EQ(eb_left.storage_ft, 200);
    EXPECT_EQ(eb_left.storage_lanes, 1);
    EXPECT_EQ(in->lane_counts.at("EBT").lanes, 2);
    EXPECT_EQ(in->lane_counts.at("SBT").shared, 2);
    EXPECT_EQ(in->lane_counts.at("NBT").shared, 1);
    EXPECT_EQ(in->lane_counts.at("NBL").lanes, 0);
    EXPECT_EQ(eb_left.origin.line, 5);  // the Lanes row
}

TEST(Lanes, WidensOnlyTheApproachesWithMoreLanesInTheTiming) {
    Cross cross;
    auto plan = cross.plan();
    ASSERT_EQ(plan.approaches.size(), 2u);
    const auto* eb = find(plan, "EB");
    ASSERT_NE(eb, nullptr);
    EXPECT_EQ(eb->edge, "W2C");
    EXPECT_EQ(eb->lanes_before, 2);
    EXPECT_EQ(eb->lanes_after, 4);
    // From the right: the right-turn lane, two through lanes, the left-turn lane.
    EXPECT_EQ(eb->lanes_of.at('R'), (std::vector<int>{0}));
    EXPECT_EQ(eb->lanes_of.at('T'), (std::vector<int>{1, 2}));
    EXPECT_EQ(eb->lanes_of.at('L'), (std::vector<int>{3}));
    const auto* sb = find(plan, "SB");
    ASSERT_NE(sb, nullptr);
    EXPECT_EQ(sb->edge, "N2C");
    EXPECT_EQ(sb->lanes_after, 3);
    // The right turn shares the rightmost through lane.
    EXPECT_EQ(sb->lanes_of.at('R'), (std::vector<int>{0}));
    EXPECT_EQ(sb->lanes_of.at('T'), (std::vector<int>{0, 1}));
    EXPECT_EQ(sb->lanes_of.at('L'), (std::vector<int>{2}));
    EXPECT_EQ(find(plan, "NB"), nullptr);
    EXPECT_EQ(find(plan, "WB"), nullptr);
}

TEST(Lanes, TheWidenedNetConnectsEachLaneAsTheLaneGroups) {
    Cross cross;
    fs::path dir = test::scratch_dir("signals_lanes");
    signals::apply_lane_plan(cross.net, cross.plan(), dir / "net.net.xml");
    auto net = net::Network::load(dir / "net.net.xml");
    EXPECT_EQ(net.find_edge("W2C")->lanes.size(), 4u);
    EXPECT_EQ(net.find_edge("N2C")->lanes.size(), 3u);
    EXPECT_EQ(net.find_edge("S2C")->lanes.size(), 2u);
    // Eastbound (W2C): right onto C2S from lane 0 only, through onto C2E from lanes 1 and 2
    // (one exit lane each), left onto C2N from lane 3 onto its left lane.
    EXPECT_EQ(lane_pairs(net, "W2C", "C2S"), (std::set<std::pair<int, int>>{{0, 0}}));
    EXPECT_EQ(lane_pairs(net, "W2C", "C2E"), (std::set<std::pair<int, int>>{{1, 0}, {2, 1}}));
    EXPECT_EQ(lane_pairs(net, "W2C", "C2N"), (std::set<std::pair<int, int>>{{3, 1}}));
    // Southbound (N2C): right (west, C2W) and through (C2S) share lane 0.
    EXPECT_EQ(lane_pairs(net, "N2C", "C2W"), (std::set<std::pair<int, int>>{{0, 0}}));
    EXPECT_EQ(lane_pairs(net, "N2C", "C2S"), (std::set<std::pair<int, int>>{{0, 0}, {1, 1}}));
    EXPECT_EQ(lane_pairs(net, "N2C", "C2E"), (std::set<std::pair<int, int>>{{2, 1}}));
    // The approaches the timing leaves alone keep the map's connections.
    EXPECT_EQ(lane_pairs(net, "S2C", "C2N"), lane_pairs(cross.net, "S2C", "C2N"));
    // The new lanes keep the edge's permissions.
    EXPECT_EQ(net.find_edge("W2C")->lanes[3].disallow, cross.net.find_edge("W2C")->lanes[0].disallow);
    EXPECT_EQ(net.find_edge("W2C")->lanes[3].allow, cross.net.find_edge("W2C")->lanes[0].allow);
}

TEST(Lanes, ABusLaneAtTheKerbKeepsItsLinksAndTheCarLanesAreLaidOutBesideIt) {
    // W2C's kerb lane is a bus lane and its other lane a car lane. The timing's eastbound lanes
    // (one right, two through, one left) are car lanes, as Synchro counts them: they are laid out
    // to the left of the bus lane (5 lanes), the lanes added take the car lane's permissions (not
    // the kerb's), the bus lane keeps the map's links, and no car movement leaves from it: the
    // right turn onto C2S runs from lane 1, the right-turn lane.
    Cross cross;
    cross.net = net::Network::load(test::fixture_net("cross-buslane"));
    ASSERT_FALSE(cross.net.find_edge("W2C")->lanes[0].allows_passenger());
    EXPECT_EQ(cross.net.find_edge("W2C")->kerb_lanes_without_cars(), 1);
    std::set<std::tuple<std::string, int, int>> bus_links_before;
    for (const auto* c : cross.net.connections_from("W2C"))
        if (c->from_lane == 0) bus_links_before.insert({c->to, c->from_lane, c->to_lane});
    ASSERT_FALSE(bus_links_before.empty());
    auto plan = cross.plan();
    const auto* eb = find(plan, "EB");
    ASSERT_NE(eb, nullptr);
    EXPECT_EQ(eb->kerb_lanes, 1);
    EXPECT_EQ(eb->lanes_after, 5);
    EXPECT_EQ(eb->lanes_of.at('R'), (std::vector<int>{1}));
    EXPECT_EQ(eb->lanes_of.at('T'), (std::vector<int>{2, 3}));
    EXPECT_EQ(eb->lanes_of.at('L'), (std::vector<int>{4}));

    fs::path dir = test::scratch_dir("signals_lanes_bus");
    signals::apply_lane_plan(cross.net, plan, dir / "net.net.xml");
    auto net = net::Network::load(dir / "net.net.xml");
    const auto& lanes = net.find_edge("W2C")->lanes;
    ASSERT_EQ(lanes.size(), 5u);
    EXPECT_FALSE(lanes[0].allows_passenger());
    for (size_t i = 1; i < lanes.size(); ++i) EXPECT_TRUE(lanes[i].allows_passenger()) << "lane " << i;
    std::set<std::tuple<std::string, int, int>> bus_links_after;
    for (const auto* c : net.connections_from("W2C"))
        if (c->from_lane == 0) bus_links_after.insert({c->to, c->from_lane, c->to_lane});
    EXPECT_EQ(bus_links_after, bus_links_before);
    std::set<int> right_lanes;
    for (auto [from, to] : lane_pairs(net, "W2C", "C2S"))
        if (from > 0) right_lanes.insert(from);
    EXPECT_EQ(right_lanes, (std::set<int>{1}));
}

TEST(Lanes, AShortExitStubGetsTheThroughLanesItLeadsOn) {
    // Eastbound's two through lanes (W2C widened to 4) leave onto C2E, a 10 m stub of one lane
    // before two lanes go on (E12E): the stub gets two lanes, one for each through lane.
    Cross cross;
    cross.net = net::Network::load(test::fixture_net("cross-stub"));
    auto plan = cross.plan();
    const auto* stub = find(plan, "EB exit");
    ASSERT_NE(stub, nullptr);
    EXPECT_TRUE(stub->exit_stub);
    EXPECT_EQ(stub->edge, "C2E");
    EXPECT_EQ(stub->lanes_before, 1);
    EXPECT_EQ(stub->lanes_after, 2);
    fs::path dir = test::scratch_dir("signals_lanes_stub");
    signals::apply_lane_plan(cross.net, plan, dir / "net.net.xml");
    auto net = net::Network::load(dir / "net.net.xml");
    EXPECT_EQ(net.find_edge("C2E")->lanes.size(), 2u);
    EXPECT_EQ(lane_pairs(net, "W2C", "C2E"), (std::set<std::pair<int, int>>{{1, 0}, {2, 1}}));
    EXPECT_EQ(lane_pairs(net, "C2E", "E12E"), (std::set<std::pair<int, int>>{{0, 0}, {1, 1}}));

    // A stub as long as a lane drop needs is a bottleneck of the map's, and stays.
    fs::path long_dir = test::scratch_dir("signals_lanes_long_exit");
    fs::path sources = test::source_dir() / "data" / "fixtures";
    fs::path nodes =
        test::write_edited(sources / "cross-stub.nod.xml", long_dir / "n.nod.xml", {{"x=\"10\"", "x=\"60\""}});
    sumo::run_tool("netconvert", {"-n", nodes.string(), "-e", (sources / "cross-stub.edg.xml").string(), "-o",
                                  (long_dir / "net.net.xml").string(), "--no-warnings", "true"});
    cross.net = net::Network::load(long_dir / "net.net.xml");
    EXPECT_EQ(find(cross.plan(), "EB exit"), nullptr);
}

TEST(Lanes, AnApproachWithTheTimingsLaneCountIsLaidOutAnewWhereATurnHasMoreLanes) {
    // Eastbound as one left lane and a through lane shared with the left (Synchro's Shared 1):
    // two lanes, as the map has, but the left turn on both where the map has it on lane 1 only.
    Cross cross;
    fs::path dir = test::scratch_dir("signals_lanes_relaid");
    test::write_edited(fixture("cross-lanes.utdf.csv"), dir / "timing.csv",
                       {{"Lanes,7,0,1,1,1,2,0,1,2,1,1,1,0", "Lanes,7,0,1,1,1,2,0,1,1,0,1,1,0"},
                        {"Shared,7,0,1,,0,2,,0,0,,0,2,", "Shared,7,0,1,,0,2,,0,1,,0,2,"}});
    cross.timing = signals::read_utdf(dir / "timing.csv");
    auto plan = cross.plan();
    const auto* eb = find(plan, "EB");
    ASSERT_NE(eb, nullptr);
    EXPECT_TRUE(eb->relaid);
    EXPECT_EQ(eb->lanes_before, 2);
    EXPECT_EQ(eb->lanes_after, 2);
    EXPECT_EQ(eb->lanes_of.at('L'), (std::vector<int>{0, 1}));
    signals::apply_lane_plan(cross.net, plan, dir / "net.net.xml");
    auto net = net::Network::load(dir / "net.net.xml");
    EXPECT_EQ(net.find_edge("W2C")->lanes.size(), 2u);
    std::set<int> left_lanes;
    for (auto [from, to] : lane_pairs(net, "W2C", "C2N")) left_lanes.insert(from);
    EXPECT_EQ(left_lanes, (std::set<int>{0, 1}));
    // The connections into it are the map's.
    EXPECT_EQ(lane_pairs(net, "C2W", "W2C"), lane_pairs(cross.net, "C2W", "W2C"));
    // The approaches whose movements have their lanes in the map are not touched.
    EXPECT_EQ(find(plan, "NB"), nullptr);
    EXPECT_EQ(find(plan, "WB"), nullptr);
}

TEST(Lanes, LanesFanningOutShareNoExitLaneAndEachKeepsOneThatGoesOn) {
    // Equal shares: each exit lane to the lane whose share holds its centre.
    EXPECT_EQ(signals::split_lanes(2, 5, {}), (std::vector<int>{0, 2, 5}));
    EXPECT_EQ(signals::split_lanes(2, 3, {}), (std::vector<int>{0, 1, 3}));
    EXPECT_EQ(signals::split_lanes(3, 5, {}), (std::vector<int>{0, 2, 3, 5}));
    EXPECT_EQ(signals::split_lanes(2, 2, {}), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(signals::split_lanes(1, 4, {}), (std::vector<int>{0, 4}));
    // 0415 eastbound, R R T T L: equal shares would give lane 0 no through lane.
    EXPECT_EQ(signals::split_lanes(2, 5, {false, false, true, true, false}), (std::vector<int>{0, 3, 5}));
    // Through lanes on the left: the cut moves the other way.
    EXPECT_EQ(signals::split_lanes(2, 4, {false, false, true, true}), (std::vector<int>{0, 3, 4}));
    // One lane that goes on: only one lane can have it, and the shares stay equal.
    EXPECT_EQ(signals::split_lanes(2, 4, {false, false, false, true}), (std::vector<int>{0, 2, 4}));
    EXPECT_EQ(signals::split_lanes(2, 4, {true, true, false, false}), (std::vector<int>{0, 1, 4}));
}

TEST(Lanes, AShortPocketEdgeGetsItsStorageFromTheEdgeBefore) {
    // The west arm has its third lane for the last 12 m only (P2C), after 178 m of two (W2P):
    // 600 through vehicles an hour at a 90 s cycle queue far past it, so W2P is given P2C's three
    // lanes, each straight on; at 20 an hour the pocket holds the queue and nothing changes.
    net::Network net = net::Network::load(test::fixture_net("cross-pocket"));
    std::vector<sites::SiteJunction> sites{{"site-c", "C", {}, ""}};
    const std::map<std::string, double> cycles{{"site-c", 90}};
    auto storage = [&](double through) {
        std::map<std::string, std::map<std::string, double>> volumes{
            {"site-c", {{"EBT", through}, {"EBL", through / 6}, {"EBR", through / 6}}}};
        return signals::plan_pocket_storage(net, sites, movements::classify_site, {}, volumes, cycles);
    };
    EXPECT_TRUE(storage(20).empty());
    auto busy = storage(600);
    ASSERT_EQ(busy.size(), 1u);
    const signals::WidenedApproach& w = busy.front();
    EXPECT_TRUE(w.storage);
    EXPECT_EQ(w.approach, "EB storage");
    EXPECT_EQ(w.edge, "W2P");
    EXPECT_EQ(w.lanes_before, 2);
    EXPECT_EQ(w.lanes_after, 3);

    fs::path dir = test::scratch_dir("signals_lanes_storage");
    signals::LanePlan plan;
    plan.approaches = busy;
    signals::apply_lane_plan(net, plan, dir / "net.net.xml");
    auto widened = net::Network::load(dir / "net.net.xml");
    EXPECT_EQ(widened.find_edge("W2P")->lanes.size(), 3u);
    EXPECT_EQ(lane_pairs(widened, "W2P", "P2C"), (std::set<std::pair<int, int>>{{0, 0}, {1, 1}, {2, 2}}));
    // The approach's own connections at the signal are the map's.
    for (const char* exit : {"C2N", "C2E", "C2S"})
        EXPECT_EQ(lane_pairs(widened, "P2C", exit), lane_pairs(net, "P2C", exit)) << exit;
}

TEST(Lanes, ABadLaneCountNamesFileLineAndColumn) {
    fs::path dir = test::scratch_dir("signals_lanes_bad");
    test::write_edited(fixture("cross-lanes.utdf.csv"), dir / "bad.csv", {{"Shared,7,0,1,", "Shared,7,0,5,"}});
    try {
        signals::read_utdf(dir / "bad.csv");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 6);
        EXPECT_EQ(e.field(), "NBT");
        EXPECT_NE(std::string(e.what()).find("from 0 to 3"), std::string::npos) << e.what();
    }
}
