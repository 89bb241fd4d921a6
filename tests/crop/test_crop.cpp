// Cropping a net to the counted corridor (data/fixtures/calib/corridor: counted signals A and
// B on a main road, a driveway D between them, side streets, roads beyond the corridor).
#include "crop/crop.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;

namespace {
movements::MovementTable corridor_movements() {
    movements::MovementTable t;
    t.rows.push_back({"SA", "A", "EB", 'T', "W2A", "A2D", 's', 100});
    t.rows.push_back({"SA", "A", "WB", 'T', "D2A", "A2W", 's', 100});
    t.rows.push_back({"SA", "A", "SB", 'R', "N12A", "A2W", 'r', 30});
    t.rows.push_back({"SB", "B", "EB", 'T', "D2B", "B2E", 's', 100});
    t.rows.push_back({"SB", "B", "WB", 'T', "E2B", "B2D", 's', 100});
    t.rows.push_back({"SB", "B", "NB", 'L', "S12B", "B2D", 'l', 20});
    return t;
}
std::filesystem::path corridor_net() {
    std::filesystem::create_directories(test::fixture_dir() / "calib");
    return test::fixture_net("calib/corridor");
}
}  // namespace

TEST(Crop, KeepsTheCorridorSideStreetsToTheirFirstJunctionAndDrivewayStubs) {
    auto net = net::Network::load(corridor_net());
    auto r = crop::corridor_edges(net, corridor_movements());
    std::set<std::string> expected{// counted movements
                                   "W2A", "A2D", "D2A", "A2W", "N12A", "D2B", "B2E", "E2B", "B2D", "S12B",
                                   // side streets: upstream of W2A and downstream of A2W through
                                   // the plain node W; A's north street upstream through N1 up
                                   // to the junction N2 (its other branches are not kept)
                                   "X2W", "W2X", "N22N1",
                                   // the driveway's stub
                                   "D2P", "P2D"};
    EXPECT_EQ(r.kept, expected);
    EXPECT_EQ(r.stubs, (std::set<std::string>{"D2P", "P2D"}));
    EXPECT_EQ(r.links, 2u);  // A -> B and B -> A
    crop::CropOptions no_stubs;
    no_stubs.stubs = false;
    EXPECT_FALSE(crop::corridor_edges(net, corridor_movements(), no_stubs).kept.count("D2P"));
    // A short entry/exit is followed on straight through the next junction: with 1000 m asked
    // for, B's east leg (400 m to the junction E) continues straight to G, not to F.
    crop::CropOptions long_entries;
    long_entries.min_entry_length = 1000;
    auto longer = crop::corridor_edges(net, corridor_movements(), long_entries).kept;
    EXPECT_TRUE(longer.count("G2E"));
    EXPECT_TRUE(longer.count("E2G"));
    EXPECT_FALSE(longer.count("E2F"));
    EXPECT_FALSE(longer.count("F2E"));
}

TEST(Crop, WritesANetThatKeepsIdsAndTheSignals) {
    auto net = net::Network::load(corridor_net());
    auto out = test::scratch_dir("calib_crop") / "cropped.net.xml";
    auto r = crop::crop_to_corridor(net, corridor_movements(), out);
    auto cropped = net::Network::load(out);
    size_t normal = 0;
    for (const auto& e : cropped.edges()) {
        if (e.is_internal()) continue;
        ++normal;
        EXPECT_TRUE(r.kept.count(e.id)) << e.id;
    }
    EXPECT_EQ(normal, r.kept.size());
    ASSERT_NE(cropped.find_junction("A"), nullptr);
    EXPECT_EQ(cropped.find_junction("A")->type, "traffic_light");
    EXPECT_EQ(cropped.find_junction("B")->type, "traffic_light");
    EXPECT_EQ(cropped.find_junction("G"), nullptr);
    EXPECT_EQ(cropped.find_edge("E2F"), nullptr);
    EXPECT_EQ(cropped.find_edge("N22N2W"), nullptr);
}
