// The main road's right of way at uncounted junctions (signals/right_of_way.hpp), on the tee as
// a net without a type map makes it (data/fixtures/tee-fast-side.edg.xml).
#include "signals/right_of_way.hpp"

#include "sumo/tools.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {

const std::unordered_set<std::string> kMainRoad{"W2T", "T2E", "E2T", "T2W"};

// The states of the links from `from` to `to` (one per lane pair).
std::string link_states(const net::Network& net, const std::string& from, const std::string& to) {
    std::string states;
    for (const net::Connection* c : net.connections_from(from))
        if (c->to == to) states += c->state;
    return states;
}

// The connections between normal edges (the internal ones change with who waits where).
std::set<std::string> normal_connections(const net::Network& net) {
    std::set<std::string> out;
    for (const auto& c : net.connections())
        if (!net.find_edge(c.from)->is_internal())
            out.insert(c.from + "_" + std::to_string(c.from_lane) + ">" + c.to + "_" + std::to_string(c.to_lane));
    return out;
}

// The tee built by netconvert from `nodes` and `edges` into dir/NAME.net.xml, with `options`.
net::Network built_tee(const fs::path& dir, const std::string& name, const fs::path& nodes, const fs::path& edges,
                       std::vector<std::string> options = {}) {
    fs::path out = dir / (name + ".net.xml");
    options.insert(options.end(), {"--node-files", nodes.string(), "--edge-files", edges.string(), "--output-file",
                                   out.string(), "--no-warnings", "true"});
    sumo::run_tool("netconvert", options);
    return net::Network::load(out);
}

const fs::path kFixtures = test::source_dir() / "data" / "fixtures";

}  // namespace

TEST(RightOfWay, TheMainRoadYieldingToAFasterSideStreetIsGivenTheRightOfWay) {
    auto net = net::Network::load(test::fixture_net("tee-fast-side"));
    // the map's right of way: the side street and the west leg are major, the main road's
    // eastbound through yields
    ASSERT_EQ(net.find_junction("T")->type, "priority");
    ASSERT_NE(link_states(net, "W2T", "T2E").find('m'), std::string::npos) << link_states(net, "W2T", "T2E");

    signals::RightOfWayPlan plan = signals::plan_main_road_priority(net, kMainRoad, {});
    ASSERT_EQ(plan.yields.size(), 1u);
    EXPECT_EQ(plan.yields[0].junction, "T");
    EXPECT_EQ(plan.yields[0].type, "priority");
    EXPECT_EQ(plan.yields[0].yields_to, std::vector<std::string>{"S2T"});
    EXPECT_EQ(plan.yields[0].main_edges.size(), 4u);
    EXPECT_TRUE(plan.priority_junctions.empty());
    ASSERT_EQ(plan.edge_priority.size(), 4u);  // one above the side street's -1
    for (const auto& id : kMainRoad) {
        EXPECT_EQ(plan.edge_priority.at(id).before, -1) << id;
        EXPECT_EQ(plan.edge_priority.at(id).after, 0) << id;
    }

    fs::path out = test::scratch_dir("right-of-way") / "main.net.xml";
    signals::apply_right_of_way(net, plan, out);
    auto patched = net::Network::load(out);
    EXPECT_EQ(patched.find_edge("W2T")->priority, 0);
    EXPECT_EQ(patched.find_edge("S2T")->priority, -1);
    EXPECT_EQ(link_states(patched, "W2T", "T2E"), "MM");
    EXPECT_EQ(link_states(patched, "E2T", "T2W"), "MM");
    EXPECT_EQ(link_states(patched, "S2T", "T2E"), "m");  // the side street now yields
    EXPECT_EQ(normal_connections(patched), normal_connections(net));
    EXPECT_TRUE(signals::plan_main_road_priority(patched, kMainRoad, {}).empty());
}

TEST(RightOfWay, CountedJunctionsAndOtherRoadsAreLeftAsTheMapHasThem) {
    auto net = net::Network::load(test::fixture_net("tee-fast-side"));
    // a counted junction is the counts' and the lights' business
    EXPECT_TRUE(signals::plan_main_road_priority(net, kMainRoad, {"T"}).empty());
    // the side street and the east leg as the "main road": they are major already
    EXPECT_TRUE(signals::plan_main_road_priority(net, {"S2T", "T2S", "W2T", "T2W"}, {}).empty());
    // the tee as mapped with priorities: the main road is major, nothing to do
    auto mapped = net::Network::load(test::fixture_net("tee"));
    EXPECT_TRUE(signals::plan_main_road_priority(mapped, kMainRoad, {}).empty());
}

TEST(RightOfWay, ARightBeforeLeftJunctionOnTheMainRoadBecomesAPriorityJunction) {
    fs::path dir = test::scratch_dir("right-of-way-rbl");
    fs::path nodes = test::write_edited(kFixtures / "tee.nod.xml", dir / "rbl.nod.xml",
                                        {{"<node id=\"T\" x=\"0\" y=\"0\" type=\"priority\"/>",
                                          "<node id=\"T\" x=\"0\" y=\"0\" type=\"right_before_left\"/>"}});
    auto net = built_tee(dir, "rbl", nodes, kFixtures / "tee.edg.xml");
    ASSERT_EQ(net.find_junction("T")->type, "right_before_left");
    signals::RightOfWayPlan plan = signals::plan_main_road_priority(net, kMainRoad, {});
    ASSERT_EQ(plan.yields.size(), 1u);
    EXPECT_EQ(plan.yields[0].yields_to, std::vector<std::string>{"S2T"});  // on the right of eastbound
    EXPECT_EQ(plan.priority_junctions, std::vector<std::string>{"T"});
    EXPECT_TRUE(plan.edge_priority.empty());  // the main road's priority 2 is above the side street's 1
    signals::apply_right_of_way(net, plan, dir / "main.net.xml");
    auto patched = net::Network::load(dir / "main.net.xml");
    EXPECT_EQ(patched.find_junction("T")->type, "priority");
    EXPECT_EQ(link_states(patched, "W2T", "T2E"), "M");
    EXPECT_TRUE(signals::plan_main_road_priority(patched, kMainRoad, {}).empty());
}

TEST(RightOfWay, ASideRoadAsWideAsTheMainRoadKeepsTheMapsRightOfWay) {
    // The fast side street with two lanes like the main road: it may be the bigger road (a
    // corridor's extension can meet a highway without a light), so the map stays as it is.
    fs::path dir = test::scratch_dir("right-of-way-wide");
    fs::path edges = test::write_edited(kFixtures / "tee-fast-side.edg.xml", dir / "wide.edg.xml",
                                        {{"<edge id=\"S2T\" from=\"S\" to=\"T\" numLanes=\"1\"",
                                          "<edge id=\"S2T\" from=\"S\" to=\"T\" numLanes=\"2\""}});
    auto net = built_tee(dir, "wide", kFixtures / "tee.nod.xml", edges);
    ASSERT_NE(link_states(net, "W2T", "T2E").find('m'), std::string::npos);  // the main road yields
    EXPECT_TRUE(signals::plan_main_road_priority(net, kMainRoad, {}).empty());
}

TEST(RightOfWay, ANetWithoutInternalLinksIsReadTheSameWay) {
    fs::path dir = test::scratch_dir("right-of-way-no-internal");
    auto net = built_tee(dir, "plain", kFixtures / "tee.nod.xml", kFixtures / "tee-fast-side.edg.xml",
                         {"--no-internal-links", "true"});
    signals::RightOfWayPlan plan = signals::plan_main_road_priority(net, kMainRoad, {});
    ASSERT_EQ(plan.yields.size(), 1u);
    EXPECT_EQ(plan.yields[0].yields_to, std::vector<std::string>{"S2T"});
    signals::apply_right_of_way(net, plan, dir / "main.net.xml");
    auto patched = net::Network::load(dir / "main.net.xml");
    EXPECT_EQ(link_states(patched, "W2T", "T2E"), "MM");
    EXPECT_TRUE(signals::plan_main_road_priority(patched, kMainRoad, {}).empty());
}
