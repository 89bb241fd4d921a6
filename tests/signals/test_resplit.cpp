// Re-timing splits for counted flows on the fixture cross (INTID 7, cycle 90 s), against a hand
// computation; the programs built from the result still add up to the cycle.
#include "signals/resplit.hpp"

#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/programs.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {
fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / "signals" / name;
}
}  // namespace

TEST(Resplit, GivesEveryCriticalPhaseTheSameGreenPerFlowRatio) {
    auto timing = signals::read_utdf(fixture("cross.utdf.csv"));
    const signals::Intersection& in = *timing.find("7");
    // Flow ratios at 1800 veh/h per lane (one lane per group; NB's left has no lane of its own
    // and joins the through): EBL 0.1 (D5), EBT 0.4 (D2), WBL 0.05 (D1), WBT 0.3 (D6),
    // NBT 0.1 (D8), SBT 0.05 (D4).
    signals::GroupVolumes flows{{"EBL", 180}, {"EBT", 720}, {"WBL", 90}, {"WBT", 540},
                                {"NBL", 60},  {"NBT", 120}, {"SBT", 90}};
    std::vector<std::string> notes;
    auto out = signals::resplit(in, flows, {}, notes);
    // Webster's split: the cycle less the critical rings' clearances (barrier 1: 4 + 6 s,
    // barrier 2: 6 s) is 74 s of green, shared 0.45 : 0.10 by the barriers' critical ratios;
    // inside each ring the barrier's green goes by the phases' ratios. No minimum binds.
    double barrier1 = 74 * 0.45 / 0.55, barrier2 = 74 * 0.10 / 0.55;
    EXPECT_NEAR(out.phases.at(1).max_green, barrier1 * 0.05 / 0.45, 1e-9);
    EXPECT_NEAR(out.phases.at(2).max_green, barrier1 * 0.40 / 0.45, 1e-9);
    EXPECT_NEAR(out.phases.at(5).max_green, barrier1 * 0.10 / 0.40, 1e-9);
    EXPECT_NEAR(out.phases.at(6).max_green, barrier1 * 0.30 / 0.40, 1e-9);
    EXPECT_NEAR(out.phases.at(4).max_green, barrier2, 1e-9);
    EXPECT_NEAR(out.phases.at(8).max_green, barrier2, 1e-9);
    // The critical phases D2 and D8 run at the same degree of saturation (flow ratio x cycle /
    // green), which is what Webster's split is for.
    EXPECT_NEAR(0.40 / out.phases.at(2).max_green, 0.10 / out.phases.at(8).max_green, 1e-12);
    // Everything else is the plan's.
    EXPECT_DOUBLE_EQ(out.phases.at(2).min_green, in.phases.at(2).min_green);
    EXPECT_DOUBLE_EQ(out.phases.at(2).yellow, in.phases.at(2).yellow);
    EXPECT_DOUBLE_EQ(out.plan.cycle, 90);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("D2 36 -> 53.8 s"), std::string::npos) << notes[0];
    // The programs built from it keep the cycle.
    signals::Timing retimed = timing;
    retimed.intersections["7"] = out;
    auto net = net::Network::load(test::fixture_net("cross"));
    auto set = signals::build_programs(net, {{"site-c", "C", {}, "7"}}, retimed, movements::classify_site);
    ASSERT_EQ(set.programs.size(), 1u);
    EXPECT_NEAR(set.programs[0].total_duration(), 90.0, 1e-6);
}

TEST(Resplit, APhaseHeldAtItsMinimumLeavesTheRestToTheOthers) {
    auto timing = signals::read_utdf(fixture("cross.utdf.csv"));
    const signals::Intersection& in = *timing.find("7");
    // WBL 9 veh/h (ratio 0.005) would get 74 / 0.505 x 0.005 = 0.7 s: it keeps its 4 s minimum,
    // and the rest of its ring's green goes to D2.
    signals::GroupVolumes flows{{"EBL", 180}, {"EBT", 720}, {"WBL", 9}, {"WBT", 540},
                                {"NBL", 60},  {"NBT", 120}, {"SBT", 90}};
    std::vector<std::string> notes;
    auto out = signals::resplit(in, flows, {}, notes);
    double barrier1 = 74 * 0.405 / 0.505;
    EXPECT_NEAR(out.phases.at(1).max_green, 4, 1e-9);
    EXPECT_NEAR(out.phases.at(2).max_green, barrier1 - 4, 1e-9);
    EXPECT_NEAR(out.phases.at(5).max_green, barrier1 * 0.10 / 0.40, 1e-9);
    EXPECT_NEAR(out.phases.at(4).max_green, 74 * 0.10 / 0.505, 1e-9);
}

TEST(Resplit, WithoutCountedFlowThePlanIsKept) {
    auto timing = signals::read_utdf(fixture("cross.utdf.csv"));
    const signals::Intersection& in = *timing.find("7");
    std::vector<std::string> notes;
    auto out = signals::resplit(in, {{"EBU", 0}}, {}, notes);
    for (const auto& [n, t] : in.phases) EXPECT_DOUBLE_EQ(out.phases.at(n).max_green, t.max_green) << n;
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("no counted flow"), std::string::npos);
}
