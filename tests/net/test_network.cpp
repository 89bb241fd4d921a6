#include "net/network.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace crossroads;
using namespace crossroads::net;

TEST(Network, ReadsTheFourWayFixture) {
    Network net = Network::load(test::fixture_net("cross"));
    const Junction* c = net.find_junction("C");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->type, "traffic_light");
    EXPECT_EQ(c->incoming_edges.size(), 4u);
    EXPECT_EQ(c->outgoing_edges.size(), 4u);
    ASSERT_NE(net.find_edge("N2C"), nullptr);
    EXPECT_NEAR(net.find_edge("N2C")->speed(), 13.89, 1e-6);
    EXPECT_EQ(net.find_edge("N2C")->lanes.size(), 2u);
    EXPECT_FALSE(net.tl_logics().empty());
    // every connection between normal edges at C is signalled and has an internal lane
    int signalled = 0;
    for (const auto& conn : net.connections()) {
        const Edge* from = net.find_edge(conn.from);
        if (from->is_internal() || from->to != "C") continue;
        EXPECT_EQ(conn.tl, "C");
        EXPECT_GE(conn.link_index, 0);
        EXPECT_FALSE(conn.via.empty());
        ++signalled;
    }
    EXPECT_EQ(signalled, 20);  // per leg: right and through from lane 0, through, left and U-turn from lane 1
}

TEST(Network, LegsGetCompassBounds) {
    Network net = Network::load(test::fixture_net("cross"));
    std::map<std::string, std::string> bound;
    for (const auto& leg : net.legs("C")) bound[leg.edge] = leg.bound;
    EXPECT_EQ(bound["S2C"], "NB");  // arriving from the south, travelling north
    EXPECT_EQ(bound["N2C"], "SB");
    EXPECT_EQ(bound["W2C"], "EB");
    EXPECT_EQ(bound["E2C"], "WB");
}

TEST(Network, MovementsCarryTurns) {
    Network net = Network::load(test::fixture_net("cross"));
    std::map<std::pair<std::string, std::string>, Turn> turns;
    for (const auto& m : net.movements("C")) turns[{m.from, m.to}] = m.turn;
    EXPECT_EQ(turns.at({"S2C", "C2N"}), Turn::through);
    EXPECT_EQ(turns.at({"S2C", "C2W"}), Turn::left);
    EXPECT_EQ(turns.at({"S2C", "C2E"}), Turn::right);
    EXPECT_EQ(turns.at({"S2C", "C2S"}), Turn::uturn);
}

TEST(Network, SkewedTeeStillGetsDistinctAxes) {
    Network net = Network::load(test::fixture_net("tee"));
    std::map<std::string, std::string> bound;
    for (const auto& leg : net.legs("T")) bound[leg.edge] = leg.bound;
    ASSERT_EQ(bound.size(), 3u);
    EXPECT_EQ(bound["S2T"], "NB");  // 20 degrees off north
    EXPECT_EQ(bound["W2T"], "EB");
    EXPECT_EQ(bound["E2T"], "WB");
}

TEST(Geometry, BearingsAndAxes) {
    EXPECT_NEAR(bearing({0, 0}, {0, 1}), 0, 1e-9);
    EXPECT_NEAR(bearing({0, 0}, {1, 0}), 90, 1e-9);
    EXPECT_NEAR(bearing({0, 0}, {-1, 0}), 270, 1e-9);
    EXPECT_NEAR(angle_difference(350, 10), 20, 1e-9);
    // two legs both nearest north: one must take another axis
    auto axes = assign_axes({10, 40});
    EXPECT_EQ(axes[0], 0);
    EXPECT_EQ(axes[1], 1);
    // a corridor at 114 deg: eastbound
    EXPECT_EQ(assign_axes({114, 294, 24, 204}), (std::vector<int>{1, 3, 0, 2}));
}

TEST(Network, ClusterIdsAreOriginalIds) {
    auto dir = test::scratch_dir("net_cluster");
    write_file_atomic(dir / "c.net.xml", R"(<net version="1.15">
<location netOffset="10.00,20.00" convBoundary="0,0,100,100" origBoundary="-85,35,-84,36" projParameter="+proj=utm +zone=16 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>
<edge id="a" from="x" to="cluster_11_22" priority="1"><lane id="a_0" index="0" speed="10" length="100" shape="0,0 100,0"/></edge>
<junction id="cluster_11_22" type="priority" x="100" y="0" incLanes="a_0" intLanes="" shape="">
<param key="origId" value="33"/></junction>
<junction id="x" type="dead_end" x="0" y="0" incLanes="" intLanes="" shape=""/>
</net>)");
    Network net = Network::load(dir / "c.net.xml");
    EXPECT_TRUE(net.location().georeferenced());
    EXPECT_DOUBLE_EQ(net.location().offset_x, 10.0);
    ASSERT_NE(net.find_junction_by_original_id("22"), nullptr);
    EXPECT_EQ(net.find_junction_by_original_id("22")->id, "cluster_11_22");
    EXPECT_EQ(net.find_junction_by_original_id("33")->id, "cluster_11_22");
    EXPECT_EQ(net.find_junction_by_original_id("x")->id, "x");
}

TEST(Network, BadFilesAreLocatedErrors) {
    auto dir = test::scratch_dir("net_bad");
    write_file_atomic(dir / "broken.net.xml", "<net>\n<edge id=\"a\">\n</net>\n");
    try {
        Network::load(dir / "broken.net.xml");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_NE(std::string(e.what()).find("broken.net.xml:3"), std::string::npos);
    }
    write_file_atomic(dir / "empty.net.xml", "<net version=\"1.15\"></net>\n");
    EXPECT_THROW(Network::load(dir / "empty.net.xml"), InputError);
    EXPECT_THROW(Network::load(dir / "missing.net.xml"), InputError);
}

TEST(Network, ReadsWhichSideVehiclesDriveOn) {
    auto dir = test::scratch_dir("net-lefthand");
    const std::string edge =
        "<edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" speed=\"13.89\" "
        "length=\"100\" shape=\"0,0 100,0\"/></edge>";
    write_file_atomic(dir / "left.net.xml", "<net version=\"1.16\" lefthand=\"true\">" + edge + "</net>");
    write_file_atomic(dir / "right.net.xml", "<net version=\"1.16\">" + edge + "</net>");
    EXPECT_TRUE(net::Network::load(dir / "left.net.xml").lefthand());
    EXPECT_FALSE(net::Network::load(dir / "right.net.xml").lefthand());
}

TEST(Network, AnIdWithASpaceIsAnInputErrorWithItsLine) {
    // SUMO separates ids by spaces: such a net fails later in netconvert or duarouter, far from
    // the cause.
    auto dir = test::scratch_dir("net-space-id");
    write_file_atomic(dir / "space.net.xml",
                      "<net version=\"1.16\">\n"
                      "<edge id=\"-103 #0\" from=\"a\" to=\"b\"><lane id=\"-103 #0_0\" index=\"0\" speed=\"13.89\" "
                      "length=\"100\" shape=\"0,0 100,0\"/></edge>\n</net>\n");
    try {
        net::Network::load(dir / "space.net.xml");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.field(), "id");
        EXPECT_NE(std::string(e.what()).find("'-103 #0' contains white space"), std::string::npos) << e.what();
    }
}
