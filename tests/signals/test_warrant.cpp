// Whether a two-way stop carries a junction's counted flows (signals/warrant.hpp): the HCM
// potential capacity on known values, and which movement overloads which junction.
#include "signals/warrant.hpp"

#include <gtest/gtest.h>

using namespace crossroads::signals;

TEST(Warrant, PotentialCapacityFollowsTheGapAcceptanceFormula) {
    EXPECT_NEAR(potential_capacity(0, 7.1, 3.5), 3600.0 / 3.5, 1e-9);  // no conflicting flow
    // 1,000 veh/h against a minor through (6.5 / 4.0 s): 1000 e^-1.806 / (1 - e^-1.111)
    EXPECT_NEAR(potential_capacity(1000, 6.5, 4.0), 245.0, 0.5);
    EXPECT_LT(potential_capacity(2000, 6.5, 4.0), potential_capacity(1000, 6.5, 4.0));
}

TEST(Warrant, ASideStreetLeftAcrossABusyMainRoadOverloadsAStop) {
    // 900 veh/h each way on the main road; 100 veh/h turning left out of the side street:
    // v_c 1,800, capacity 1800 e^-3.55 / (1 - e^-1.75) = 62.6 veh/h.
    GroupVolumes flows{{"EBT", 900}, {"WBT", 900}, {"NBL", 100}, {"NBR", 50}};
    auto overload = stop_control_overload(flows);
    ASSERT_TRUE(overload);
    EXPECT_EQ(overload->movement, "NBL");
    EXPECT_DOUBLE_EQ(overload->volume, 100);
    EXPECT_DOUBLE_EQ(overload->conflicting, 1800);
    EXPECT_NEAR(overload->capacity, 62.6, 0.1);
}

TEST(Warrant, RightTurnsOutOfALightSideStreetFitAStop) {
    // NB right merges into EB: v_c is EB's 900 through, capacity 340 veh/h for the 50.
    GroupVolumes flows{{"EBT", 900}, {"WBT", 900}, {"NBR", 50}, {"SBR", 40}};
    EXPECT_FALSE(stop_control_overload(flows));
}

TEST(Warrant, TheMajorStreetIsTheBusierAxis) {
    // North-south carries more, so EB is a minor approach and its left crosses both.
    GroupVolumes flows{{"NBT", 900}, {"SBT", 900}, {"EBL", 100}};
    auto overload = stop_control_overload(flows);
    ASSERT_TRUE(overload);
    EXPECT_EQ(overload->movement, "EBL");
    // Lefts from the main road need gaps in the opposing stream only: 150 veh/h against 900 fit.
    EXPECT_FALSE(stop_control_overload({{"NBT", 900}, {"SBT", 900}, {"NBL", 150}}));
}

TEST(Warrant, ApproachesOtherThanTheFourBoundsGiveNoVerdict) {
    EXPECT_FALSE(stop_control_overload({{"NET", 2000}, {"SWT", 2000}, {"NBL", 300}}));
}
