// The conflict-resolution mechanism on hand-made situations (paper 3.3 steps 1-3).
#include "support.hpp"

#include "policy/mechanism.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossroads;
using namespace crossroads::policy;
using crossroads::policy::test::fixture;
using crossroads::policy::test::S;
using crossroads::policy::test::vehicle;

namespace {

struct Case {
    ControlledJunction junction = ControlledJunction::build(fixture("cross"), "C");
    JunctionSnapshot snap;
    std::vector<uint8_t> controlled;
    std::vector<Action> actions;
    DecisionCounts counts;
    StreamStats stats;

    void add(ZoneVehicle v, Action a) {
        controlled.push_back(v.is_rv && junction.controlled(v.stream));
        snap.zone.push_back(v);
        actions.push_back(a);
    }
    void run() {
        truth_stats(snap, 30, stats);
        Mechanism m;
        m.resolve(junction, snap, stats, controlled, actions, counts);
    }
};

}  // namespace

TEST(Mechanism, NoEntryAcrossAnOccupiedConflictingStream) {
    Case c;
    c.add(vehicle(c.junction, "S-C", 1, true, 0, 5, 1), Action::go);
    c.snap.inside[size_t(S("E-C"))] = true;
    c.run();
    EXPECT_EQ(c.actions[0], Action::stop);
    EXPECT_EQ(c.counts.conflict_decisions, 1);

    // A vehicle inside on a compatible stream (the opposite crossing) does not block.
    Case d;
    d.add(vehicle(d.junction, "S-C", 1, true, 0, 5, 1), Action::go);
    d.snap.inside[size_t(S("N-C"))] = true;
    d.snap.inside[size_t(S("S-L"))] = true;
    d.run();
    EXPECT_EQ(d.actions[0], Action::go);
    EXPECT_EQ(d.counts.conflict_decisions, 0);
}

TEST(Mechanism, HighestPriorityStreamEnters) {
    Case c;
    // S-C: the RV at the line waited 60 s, two vehicles queue behind; E-C: an RV that waited 2 s.
    c.add(vehicle(c.junction, "S-C", 1, true, 0, 60, 5), Action::go);
    c.add(vehicle(c.junction, "S-C", 7, false, 0, 50, 6), Action::go);
    c.add(vehicle(c.junction, "S-C", 13, true, 0, 40, 7), Action::go);
    c.add(vehicle(c.junction, "E-C", 1, true, 0, 2, 1), Action::go);
    c.run();
    EXPECT_GT(priority_score(c.stats, S("S-C")), priority_score(c.stats, S("E-C")));
    EXPECT_NEAR(priority_score(c.stats, S("S-C")), 0.5 * ((60.0 + 40.0) / 2 / 200 + 2.0 / 6), 1e-12);
    EXPECT_EQ(c.actions[0], Action::go);
    EXPECT_EQ(c.actions[3], Action::stop);
    // The RV behind on S-C is not an entrant: its action stays as the policy gave it.
    EXPECT_EQ(c.actions[2], Action::go);
    EXPECT_EQ(c.counts.conflict_decisions, 1);
}

TEST(Mechanism, TiesGoToTheLowerVehicleId) {
    for (long e_rank : {3L, 9L}) {
        Case c;
        c.add(vehicle(c.junction, "S-C", 2, true, 0, 10, 5), Action::go);
        c.add(vehicle(c.junction, "E-C", 2, true, 0, 10, e_rank), Action::go);
        c.run();
        ASSERT_EQ(priority_score(c.stats, S("S-C")), priority_score(c.stats, S("E-C")));
        bool e_wins = e_rank < 5;
        EXPECT_EQ(c.actions[0], e_wins ? Action::stop : Action::go) << e_rank;
        EXPECT_EQ(c.actions[1], e_wins ? Action::go : Action::stop) << e_rank;
        EXPECT_EQ(c.counts.conflict_decisions, 1);
    }
}

TEST(Mechanism, CompatibleStreamsEnterTogether) {
    Case c;
    c.add(vehicle(c.junction, "S-C", 1, true, 0, 80, 4), Action::go);   // highest score
    c.add(vehicle(c.junction, "N-C", 1, true, 0, 20, 3), Action::go);   // compatible with S-C
    c.add(vehicle(c.junction, "E-C", 1, true, 0, 40, 2), Action::go);   // conflicts with both
    c.add(vehicle(c.junction, "W-L", 1, true, 0, 0, 1), Action::stop);  // decided Stop: untouched
    c.run();
    EXPECT_EQ(c.actions[0], Action::go);
    EXPECT_EQ(c.actions[1], Action::go);
    EXPECT_EQ(c.actions[2], Action::stop);
    EXPECT_EQ(c.actions[3], Action::stop);
    EXPECT_EQ(c.counts.conflict_decisions, 1);
}

TEST(Mechanism, UncontrolledVehiclesAreIgnored) {
    Case c;
    // An HV at the E-C line and an RV turning right (uncontrolled by default) do not compete.
    c.add(vehicle(c.junction, "E-C", 1, false, 0, 90, 1), Action::go);
    c.add(vehicle(c.junction, "W-R", 1, true, 0, 90, 2), Action::go);
    c.add(vehicle(c.junction, "S-C", 1, true, 0, 1, 3), Action::go);
    c.run();
    EXPECT_EQ(c.actions[2], Action::go);
    EXPECT_EQ(c.counts.conflict_decisions, 0);
}

TEST(Mechanism, OnlyAnRvAboutToEnterIsHeldForTheJunction) {
    // E-C is occupied inside the junction. A front RV on S-C far from the line for its speed is
    // not entering yet: it keeps its Go and is checked nearer the line (mechanism.hpp).
    auto held = [](double distance, double speed) {
        Case c;
        c.add(vehicle(c.junction, "S-C", distance, true, speed, 5, 1), Action::go);
        c.snap.inside[size_t(S("E-C"))] = true;
        c.run();
        return c.actions[0] == Action::stop;
    };
    // Threshold v' + v'^2 / 9 + 1 with v' = v + 2.6: 4.351 m standing, 31.24 m at 10 m/s.
    EXPECT_TRUE(held(4.3, 0));
    EXPECT_FALSE(held(4.4, 0));
    EXPECT_FALSE(held(25, 0));
    EXPECT_TRUE(held(31.2, 10));
    EXPECT_FALSE(held(31.3, 10));
    EXPECT_TRUE(about_to_enter(vehicle(Case{}.junction, "S-C", 4.35, true, 0, 0, 1)));
    EXPECT_FALSE(about_to_enter(vehicle(Case{}.junction, "S-C", 4.36, true, 0, 0, 1)));

    // Two conflicting RVs: only the one near the line contends, so the far one is not stopped
    // even though its stream has the higher score.
    Case d;
    d.add(vehicle(d.junction, "S-C", 2, true, 0, 5, 2), Action::go);
    d.add(vehicle(d.junction, "E-C", 20, true, 3, 150, 1), Action::go);
    d.run();
    EXPECT_GT(priority_score(d.stats, S("E-C")), priority_score(d.stats, S("S-C")));
    EXPECT_EQ(d.actions[0], Action::go);
    EXPECT_EQ(d.actions[1], Action::go);
    EXPECT_EQ(d.counts.conflict_decisions, 0);
}

TEST(Mechanism, AnRvThatCannotStopEntersAndBlocksConflictingStreams) {
    // S-C RV at 5 m doing 10 m/s (needs 11.1 m to stop at 4.5 m/s^2): it enters. The E-C RV at the
    // line, with the higher score and a lower id, is held for it; the N-C RV (compatible) goes.
    Case c;
    c.add(vehicle(c.junction, "S-C", 5, true, 10, 0, 9), Action::go);
    c.add(vehicle(c.junction, "E-C", 1, true, 0, 100, 1), Action::go);
    c.add(vehicle(c.junction, "N-C", 1, true, 0, 10, 2), Action::go);
    c.run();
    EXPECT_TRUE(committed(c.snap.zone[0]));
    EXPECT_FALSE(committed(c.snap.zone[1]));
    EXPECT_EQ(c.actions[0], Action::go);
    EXPECT_EQ(c.actions[1], Action::stop);
    EXPECT_EQ(c.actions[2], Action::go);
    EXPECT_EQ(c.counts.conflict_decisions, 1);
    // Even with a conflicting vehicle inside, a committed RV is not turned into a Stop.
    Case d;
    d.add(vehicle(d.junction, "S-C", 5, true, 10, 0, 9), Action::go);
    d.snap.inside[size_t(S("E-C"))] = true;
    d.run();
    EXPECT_EQ(d.actions[0], Action::go);
    EXPECT_EQ(d.counts.conflict_decisions, 0);
    // Boundary: 10 m/s stops in 11.11 m, plus the 0.5 m margin.
    EXPECT_TRUE(committed(vehicle(d.junction, "S-C", 11.6, true, 10, 0, 1)));
    EXPECT_FALSE(committed(vehicle(d.junction, "S-C", 11.7, true, 10, 0, 1)));
    EXPECT_FALSE(committed(vehicle(d.junction, "S-C", 0.2, true, 0, 0, 1)));  // standing at the line
}

TEST(Mechanism, AVehiclePastTheConflictPointNoLongerBlocks) {
    Case c;
    // The E-C chain crosses the S-C lanes: a finite clearance inside the chain, past its crossing.
    const InternalLane* ec = nullptr;
    for (const auto& lane : c.junction.internal_lanes())
        if (lane.stream == S("E-C") && lane.offset == 0) ec = &lane;
    ASSERT_NE(ec, nullptr);
    double clear = ec->clear_at[size_t(S("S-C"))];
    ASSERT_TRUE(std::isfinite(clear));
    EXPECT_GT(clear, 8.5);  // at least the 5 m vehicle and 3.5 m slack past a crossing at >= 0
    EXPECT_LT(clear, ec->chain_length + 8.5);
    // Compatible streams (the opposite crossing) never cross: infinite, i.e. "blocks to the end"
    // (harmless, the mechanism only asks for conflicting streams).
    EXPECT_FALSE(std::isfinite(ec->clear_at[size_t(S("W-C"))]));
    int index = c.junction.internal_index(ec->id);
    ASSERT_GE(index, 0);
    ASSERT_LT(clear, ec->length) << "the test places the vehicle on the chain's first lane";

    // Before the clearance point the E-C vehicle holds the S-C RV at the line; past it, not.
    for (double pos : {clear - 0.5, clear + 0.1}) {
        Case d;
        d.add(vehicle(d.junction, "S-C", 1, true, 0, 5, 1), Action::go);
        d.junction.occupy(d.snap, index, pos);
        EXPECT_TRUE(d.snap.inside[size_t(S("E-C"))]);
        d.run();
        EXPECT_EQ(d.actions[0], pos < clear ? Action::stop : Action::go) << pos;
    }
    // Two vehicles on E-C: the stream is clear only when both are past.
    Case e;
    e.add(vehicle(e.junction, "S-C", 1, true, 0, 5, 1), Action::go);
    e.junction.occupy(e.snap, index, clear + 0.1);
    e.junction.occupy(e.snap, index, 0.5);
    e.run();
    EXPECT_EQ(e.actions[0], Action::stop);
}
