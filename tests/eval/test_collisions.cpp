// The collision classifier on the committed cross pack (tests/eval/packs/cross): junction C has
// 20 links; its <request> rows make link 3 (:C_20_0, the north left turn past its internal
// junction) and link 18 (:C_26_0, the west left turn) foes, and link 0 (:C_0_0, the north right
// turn) and link 10 (:C_10_0, the south right turn) not.
#include "eval/collisions.hpp"
#include "eval/results.hpp"

#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;
using namespace crossroads::eval;

namespace {

net::Network cross_net() {
    return net::Network::load(test::source_dir() / "tests" / "eval" / "packs" / "cross" / "net.net.xml");
}

CollisionRow at(const std::string& lane, const std::string& a, const std::string& b) {
    CollisionRow r;
    r.lane = lane;
    r.collider_lane = a;
    r.victim_lane = b;
    return r;
}

}  // namespace

TEST(Collisions, ClassifiesByPlaceAndLinks) {
    auto net = cross_net();
    ASSERT_TRUE(net.find_junction("C")->foes(3, 18));
    ASSERT_FALSE(net.find_junction("C")->foes(0, 10));
    CollisionClassifier classifier(net);

    auto crossing = at(":C_20_0", ":C_20_0", ":C_26_0");
    classifier.classify(crossing);
    EXPECT_EQ(crossing.junction, "C");
    EXPECT_EQ(crossing.collider_link, 3);
    EXPECT_EQ(crossing.victim_link, 18);
    EXPECT_TRUE(crossing.foes);
    EXPECT_EQ(crossing.cls, CollisionClass::foe_links);

    auto apart = at(":C_0_0", ":C_0_0", ":C_10_0");  // two right turns: not foes
    classifier.classify(apart);
    EXPECT_EQ(apart.junction, "C");
    EXPECT_FALSE(apart.foes);
    EXPECT_EQ(apart.cls, CollisionClass::junction_other);

    auto same_link = at(":C_1_0", ":C_1_0", ":C_1_0");  // one behind the other inside
    classifier.classify(same_link);
    EXPECT_EQ(same_link.collider_link, 1);
    EXPECT_EQ(same_link.victim_link, 1);
    EXPECT_EQ(same_link.cls, CollisionClass::junction_other);

    auto left = at(":C_20_0", "C2E_1", ":C_26_0");  // the collider's front has left the junction
    classifier.classify(left);
    EXPECT_EQ(left.collider_link, -1);
    EXPECT_EQ(left.victim_link, 18);
    EXPECT_EQ(left.cls, CollisionClass::junction_other);

    auto lane = at("N2C_0", "N2C_0", "N2C_0");  // rear-end before the line
    classifier.classify(lane);
    EXPECT_EQ(lane.junction, "");
    EXPECT_EQ(lane.cls, CollisionClass::lane);
}

TEST(Collisions, CsvRoundTrip) {
    auto net = cross_net();
    CollisionClassifier classifier(net);
    CollisionRow r = at(":C_20_0", ":C_20_0", ":C_26_0");
    r.policy = "notl";
    r.rv_rate = 0.5;
    r.seed = 43;
    r.step = 120;
    r.collider = "hv_r1.0";
    r.victim = "hv_r10.0";
    r.type = "junction";
    r.collider_speed = 2.5;
    classifier.classify(r);
    auto dir = test::scratch_dir("collisions_csv");
    write_file_atomic(dir / "collisions.csv", collisions_csv({r}));
    auto back = read_collisions_csv(dir / "collisions.csv");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].collider, "hv_r1.0");
    EXPECT_EQ(back[0].step, 120);
    EXPECT_EQ(back[0].victim_link, 18);
    EXPECT_DOUBLE_EQ(back[0].collider_speed, 2.5);
    EXPECT_TRUE(back[0].foes);
    EXPECT_EQ(back[0].cls, CollisionClass::foe_links);
}
