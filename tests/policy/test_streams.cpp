// Stream labelling on junctions of known shape, conflict sets, controllability.
#include "support.hpp"

#include "core/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace crossroads;
using namespace crossroads::policy;
using crossroads::policy::test::fixture;
using crossroads::policy::test::S;

namespace {

std::vector<std::string> lane_ids(const ControlledJunction& j, int stream) {
    std::vector<std::string> out;
    for (int l : j.stream(stream).lanes) out.push_back(j.lanes()[size_t(l)].id);
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<int> links(const ControlledJunction& j, int stream) {
    auto v = j.stream(stream).link_indices;
    std::sort(v.begin(), v.end());
    return v;
}

}  // namespace

TEST(Streams, NamesAndTurns) {
    EXPECT_STREQ(stream_name(0), "N-C");
    EXPECT_STREQ(stream_name(7), "S-L");
    EXPECT_STREQ(stream_name(11), "W-R");
    EXPECT_EQ(stream_from_name("E-L"), 4);
    EXPECT_EQ(stream_from_name("X-C"), -1);
    EXPECT_EQ(turn_from_dir('s'), 0);
    EXPECT_EQ(turn_from_dir('l'), 1);
    EXPECT_EQ(turn_from_dir('L'), 1);
    EXPECT_EQ(turn_from_dir('t'), 1);
    EXPECT_EQ(turn_from_dir('r'), 2);
    EXPECT_EQ(turn_from_dir('R'), 2);
    EXPECT_EQ(turn_from_dir('i'), -1);
    // Driving on the left the turn across oncoming traffic is the right one (with the U-turn).
    EXPECT_EQ(turn_from_dir('r', true), 1);
    EXPECT_EQ(turn_from_dir('t', true), 1);
    EXPECT_EQ(turn_from_dir('l', true), 2);
    EXPECT_EQ(turn_from_dir('s', true), 0);
    // Travelling north means arriving on the south leg.
    EXPECT_EQ(leg_from_bound("NB"), int(LegId::S));
    EXPECT_EQ(leg_from_bound("EB"), int(LegId::W));
    EXPECT_EQ(leg_from_bound("SB"), int(LegId::N));
    EXPECT_EQ(leg_from_bound("WB"), int(LegId::E));
}

TEST(Streams, FourWayCross) {
    const auto& net = fixture("cross");
    auto j = ControlledJunction::build(net, "C");
    EXPECT_EQ(j.leg_edges()[int(LegId::N)], "N2C");
    EXPECT_EQ(j.leg_edges()[int(LegId::E)], "E2C");
    EXPECT_EQ(j.leg_edges()[int(LegId::S)], "S2C");
    EXPECT_EQ(j.leg_edges()[int(LegId::W)], "W2C");
    int controlled = 0;
    for (int s = 0; s < kStreams; ++s) {
        EXPECT_TRUE(j.stream(s).present) << stream_name(s);
        controlled += j.controlled(s);
    }
    EXPECT_EQ(controlled, 8);
    EXPECT_FALSE(j.controlled(S("N-R")));
    // Two-lane approaches: crossing on both lanes, left (and U-turn) on the left lane, right on the right.
    EXPECT_EQ(lane_ids(j, S("S-C")), (std::vector<std::string>{"S2C_0", "S2C_1"}));
    EXPECT_EQ(lane_ids(j, S("S-L")), (std::vector<std::string>{"S2C_1"}));
    EXPECT_EQ(lane_ids(j, S("S-R")), (std::vector<std::string>{"S2C_0"}));
    // Request indices, which equal the signal's link indices on this single-junction program.
    EXPECT_EQ(links(j, S("N-R")), (std::vector<int>{0}));
    EXPECT_EQ(links(j, S("N-C")), (std::vector<int>{1, 2}));
    EXPECT_EQ(links(j, S("N-L")), (std::vector<int>{3, 4}));
    EXPECT_EQ(links(j, S("W-L")), (std::vector<int>{18, 19}));
    for (const auto& c : net.connections())
        if (c.from == "E2C" && c.dir == 's') {
            auto l = links(j, S("E-C"));
            EXPECT_TRUE(std::find(l.begin(), l.end(), c.link_index) != l.end()) << c.link_index;
        }
    // Which stream a vehicle is on, from its lane and next edge.
    EXPECT_EQ(j.stream_of(j.lane_index("S2C_0"), "C2N"), S("S-C"));
    EXPECT_EQ(j.stream_of(j.lane_index("S2C_1"), "C2W"), S("S-L"));
    EXPECT_EQ(j.stream_of(j.lane_index("S2C_0"), "C2E"), S("S-R"));
    EXPECT_EQ(j.stream_of(j.lane_index("S2C_0"), "C2W"), -1);  // no left turn from the right lane
    EXPECT_EQ(j.lane_index("C2N_0"), -1);
    // Lane geometry: S2C ends at the junction travelling north.
    const auto& s2c = j.lanes()[size_t(j.lane_index("S2C_0"))];
    EXPECT_EQ(s2c.leg, int(LegId::S));
    EXPECT_NEAR(s2c.dir_x, 0.0, 1e-6);
    EXPECT_NEAR(s2c.dir_y, 1.0, 1e-6);
    EXPECT_NEAR(s2c.point_at(10).y, s2c.stop_line.y - 10, 1e-9);
}

TEST(Streams, OccupancyFollowsTheInternalChain) {
    const auto& net = fixture("cross");
    auto j = ControlledJunction::build(net, "C");
    // N2C -> C2E (left) runs over :C_3_0 and then, past the internal junction, :C_20_0.
    int first = j.internal_index(":C_3_0");
    int second = j.internal_index(":C_20_0");
    ASSERT_GE(first, 0);
    ASSERT_GE(second, 0);
    double a = net.find_lane(":C_3_0")->length, b = net.find_lane(":C_20_0")->length;
    const auto& lane2 = j.internal_lanes()[size_t(second)];
    EXPECT_EQ(lane2.stream, S("N-L"));
    EXPECT_NEAR(lane2.offset, a, 1e-9);
    EXPECT_NEAR(lane2.chain_length, a + b, 1e-9);

    JunctionSnapshot snap;
    j.occupy(snap, first, 0.0);  // the chain's start: segment 0
    j.occupy(snap, second, b);   // its end: segment 9
    EXPECT_EQ(snap.occupancy[size_t(S("N-L"))][0], 1);
    EXPECT_EQ(snap.occupancy[size_t(S("N-L"))][9], 1);
    int ones = 0;
    for (auto c : snap.occupancy[size_t(S("N-L"))]) ones += c;
    EXPECT_EQ(ones, 2);
    // Half way along the chain is segment 5 (floor of 0.5 * 10).
    JunctionSnapshot half;
    double mid = 0.5 * (a + b);
    if (mid >= a)
        j.occupy(half, second, mid - a + 1e-6);
    else
        j.occupy(half, first, mid + 1e-6);
    EXPECT_EQ(half.occupancy[size_t(S("N-L"))][5], 1);
    EXPECT_TRUE(half.inside[size_t(S("N-L"))]);
    EXPECT_FALSE(half.inside[size_t(S("N-C"))]);
    snap.clear();
    EXPECT_FALSE(snap.inside[size_t(S("N-L"))]);
    EXPECT_EQ(snap.occupancy[size_t(S("N-L"))][0], 0);
}

TEST(Streams, ThreeWaySkewedTee) {
    const auto& net = fixture("tee");
    auto j = ControlledJunction::build(net, "T");
    EXPECT_FALSE(j.has_leg(int(LegId::N)));
    EXPECT_EQ(j.leg_edges()[int(LegId::S)], "S2T");  // skewed 20 degrees, still the south leg
    EXPECT_EQ(j.leg_edges()[int(LegId::E)], "E2T");
    EXPECT_EQ(j.leg_edges()[int(LegId::W)], "W2T");
    for (const char* name : {"N-C", "N-L", "N-R", "S-C"}) {
        EXPECT_FALSE(j.stream(S(name)).present) << name;
        EXPECT_FALSE(j.controlled(S(name))) << name;
    }
    EXPECT_TRUE(j.controlled(S("S-L")));  // S2T -> T2W
    EXPECT_TRUE(j.stream(S("S-R")).present);
    EXPECT_FALSE(j.controlled(S("S-R")));
    EXPECT_TRUE(j.controlled(S("E-C")));
    EXPECT_TRUE(j.controlled(S("E-L")));  // E2T -> T2S
    EXPECT_TRUE(j.controlled(S("W-C")));
    EXPECT_EQ(j.stream_of(j.lane_index("S2T_0"), "T2W"), S("S-L"));
    EXPECT_EQ(j.stream_of(j.lane_index("W2T_0"), "T2S"), S("W-R"));
    // Absent streams conflict with nothing.
    for (int s = 0; s < kStreams; ++s) EXPECT_FALSE(j.conflicts(S("N-C"), s));
}

TEST(Streams, SkewedFourWayTakesNearestFreeAxes) {
    const auto& net = fixture("policy/skew");
    auto j = ControlledJunction::build(net, "X");
    // Arrivals travel ~197 (from A, southbound), ~284 (from B), ~9 (from D), ~113 (from F) degrees.
    EXPECT_EQ(j.leg_edges()[int(LegId::N)], "A2X");
    EXPECT_EQ(j.leg_edges()[int(LegId::E)], "B2X");
    EXPECT_EQ(j.leg_edges()[int(LegId::S)], "D2X");
    EXPECT_EQ(j.leg_edges()[int(LegId::W)], "F2X");
    // Labels agree with lib/net's legs (the count mapping uses the same).
    for (const auto& leg : net.legs("X")) EXPECT_EQ(j.leg_edges()[size_t(leg_from_bound(leg.bound))], leg.edge);
    EXPECT_EQ(j.stream_of(j.lane_index("D2X_0"), "X2A"), S("S-C"));
    EXPECT_EQ(j.stream_of(j.lane_index("D2X_0"), "X2F"), S("S-L"));
    EXPECT_EQ(j.stream_of(j.lane_index("D2X_0"), "X2B"), S("S-R"));
}

TEST(Streams, Controllability) {
    auto five = controllability(fixture("policy/five"), "P");
    EXPECT_FALSE(five.controllable);
    EXPECT_NE(five.reason.find("5 legs"), std::string::npos) << five.reason;
    try {
        ControlledJunction::build(fixture("policy/five"), "P");
        FAIL() << "a five-leg junction was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "junction");
        EXPECT_NE(std::string(e.what()).find("'P' is not controllable: 5 legs"), std::string::npos) << e.what();
        EXPECT_NE(e.file().find("five.net.xml"), std::string::npos);
    }
    EXPECT_THROW(ControlledJunction::build(fixture("cross"), "nowhere"), InputError);

    auto cross = find_controllable(fixture("cross"));
    std::vector<std::string> ok;
    for (const auto& c : cross)
        if (c.controllable) ok.push_back(c.junction);
    EXPECT_EQ(ok, (std::vector<std::string>{"C"}));
    for (const auto& c : cross)
        if (c.junction == "N") {
            EXPECT_NE(c.reason.find("1 legs"), std::string::npos) << c.reason;
        }

    for (const auto& c : find_controllable(fixture("policy/line"))) EXPECT_FALSE(c.controllable) << c.junction;
    // Restricted to the counted junctions of a pack, in the given order, without duplicates.
    auto counted = find_controllable(fixture("cross"), {"C", "N", "C", "Z"});
    ASSERT_EQ(counted.size(), 3u);
    EXPECT_TRUE(counted[0].controllable);
    EXPECT_FALSE(counted[1].controllable);
    EXPECT_EQ(counted[2].junction, "Z");
    EXPECT_EQ(counted[2].reason, "no such junction");
    EXPECT_EQ(find_controllable(fixture("cross"), {}).size(), cross.size());

    auto tee = find_controllable(fixture("tee"));
    EXPECT_EQ(std::count_if(tee.begin(), tee.end(), [](const Controllability& c) { return c.controllable; }), 1);
}

TEST(Conflicts, PaperSet) {
    const auto& net = fixture("cross");
    auto j = ControlledJunction::build(net, "C");
    EXPECT_FALSE(j.conflicts(S("S-C"), S("N-C")));
    EXPECT_FALSE(j.conflicts(S("W-C"), S("E-C")));
    EXPECT_FALSE(j.conflicts(S("S-L"), S("N-L")));
    EXPECT_FALSE(j.conflicts(S("E-L"), S("W-L")));
    EXPECT_FALSE(j.conflicts(S("S-C"), S("S-L")));
    EXPECT_FALSE(j.conflicts(S("W-L"), S("W-C")));
    EXPECT_FALSE(j.conflicts(S("S-C"), S("S-C")));
    EXPECT_TRUE(j.conflicts(S("S-C"), S("E-C")));
    EXPECT_TRUE(j.conflicts(S("S-C"), S("N-L")));
    EXPECT_TRUE(j.conflicts(S("S-L"), S("E-L")));
    // Of the 28 pairs of the 8 controlled streams, exactly the 8 pairs of C are free.
    int conflicting = 0;
    for (int a = 0; a < kStreams; ++a)
        for (int b = a + 1; b < kStreams; ++b)
            if (j.controlled(a) && j.controlled(b)) conflicting += j.conflicts(a, b);
    EXPECT_EQ(conflicting, 20);
    // Symmetric.
    for (int a = 0; a < kStreams; ++a)
        for (int b = 0; b < kStreams; ++b) EXPECT_EQ(j.conflicts(a, b), j.conflicts(b, a));
    // Uncontrolled right turns conflict with nothing.
    for (int s = 0; s < kStreams; ++s) EXPECT_FALSE(j.conflicts(S("N-R"), s)) << stream_name(s);

    // With --control-right a right turn conflicts with the streams exiting into the same road.
    auto r = ControlledJunction::build(net, "C", {true, ConflictSource::paper});
    std::vector<std::string> with_nr;
    for (int s = 0; s < kStreams; ++s)
        if (r.conflicts(S("N-R"), s)) with_nr.push_back(stream_name(s));
    EXPECT_EQ(with_nr, (std::vector<std::string>{"E-C", "S-L"}));
    EXPECT_TRUE(r.conflicts(S("W-R"), S("N-C")));
    EXPECT_TRUE(r.conflicts(S("W-R"), S("E-L")));
    EXPECT_FALSE(r.conflicts(S("W-R"), S("S-R")));
    EXPECT_TRUE(r.conflicts(S("S-C"), S("E-C")));  // the 8 streams as before
}

TEST(Conflicts, NetFoes) {
    const auto& net = fixture("cross");
    auto j = ControlledJunction::build(net, "C", {true, ConflictSource::net});
    EXPECT_EQ(j.options().conflicts, ConflictSource::net);
    EXPECT_TRUE(j.controlled(S("N-R")));  // --control-right
    // Opposing crossings and opposing lefts pass each other; crossing paths are foes.
    EXPECT_FALSE(j.conflicts(S("S-C"), S("N-C")));
    EXPECT_FALSE(j.conflicts(S("N-L"), S("S-L")));
    EXPECT_FALSE(j.conflicts(S("S-C"), S("S-L")));
    EXPECT_TRUE(j.conflicts(S("S-C"), S("E-C")));
    EXPECT_TRUE(j.conflicts(S("S-C"), S("N-L")));
    EXPECT_TRUE(j.conflicts(S("S-L"), S("W-L")));
    // Right turns: N-R merges into C2W with E-C; it does not meet the opposite right turn.
    EXPECT_TRUE(j.conflicts(S("N-R"), S("E-C")));
    EXPECT_FALSE(j.conflicts(S("N-R"), S("S-R")));
    // Symmetric, although SUMO's foe rows are written per link.
    for (int a = 0; a < kStreams; ++a)
        for (int b = 0; b < kStreams; ++b) EXPECT_EQ(j.conflicts(a, b), j.conflicts(b, a));
}

TEST(Streams, TheKerbTurnMeetsTheStreamsIntoItsExitOnEitherSide) {
    const int n_kerb = stream_from_name("N-R");
    // Right-hand: a southbound right turn exits west, where E-C and S-L exit.
    EXPECT_TRUE(paper_conflicts(n_kerb, stream_from_name("E-C"), true));
    EXPECT_TRUE(paper_conflicts(n_kerb, stream_from_name("S-L"), true));
    EXPECT_FALSE(paper_conflicts(n_kerb, stream_from_name("W-C"), true));
    // Left-hand: the southbound kerb turn goes left, east, where W-C and S's turn across exit.
    EXPECT_TRUE(paper_conflicts(n_kerb, stream_from_name("W-C"), true, true));
    EXPECT_TRUE(paper_conflicts(n_kerb, stream_from_name("S-L"), true, true));
    EXPECT_FALSE(paper_conflicts(n_kerb, stream_from_name("E-C"), true, true));
    // Uncontrolled (8 streams) it conflicts with none, on either side.
    EXPECT_FALSE(paper_conflicts(n_kerb, stream_from_name("W-C"), false, true));
}
