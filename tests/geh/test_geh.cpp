// The report's numbers against a small case computed by hand (values in the comments).
#include "geh/geh.hpp"
#include "geh/report.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossroads;
using geh::ComparisonRow;

namespace {
ComparisonRow row(const std::string& site, char movement, double begin, double end, double observed, double simulated) {
    ComparisonRow r;
    r.intersection = site;
    r.approach = "NB";
    r.movement = movement;
    r.begin = begin;
    r.end = end;
    r.observed = observed;
    r.simulated = simulated;
    return r;
}

// Two movements, two 15-minute intervals (hourly flows are 4 x the vehicles):
//   A: obs 100 sim 100 (400/400, GEH 0);  obs 50 sim 75 (200/300, GEH sqrt(40) = 6.3246)
//   B: obs 25 sim 20 (100/80, GEH sqrt(800/180) = 2.1082);  obs 0 sim 0 (GEH 0)
std::vector<ComparisonRow> hand_case() {
    return {row("S", 'T', 0, 900, 100, 100), row("S", 'T', 900, 1800, 50, 75), row("S", 'L', 0, 900, 25, 20),
            row("S", 'L', 900, 1800, 0, 0)};
}
}  // namespace

TEST(Geh, Formula) {
    EXPECT_DOUBLE_EQ(geh::geh(0, 0), 0.0);
    EXPECT_NEAR(geh::geh(300, 200), std::sqrt(40.0), 1e-12);
    EXPECT_NEAR(geh::geh(200, 300), std::sqrt(40.0), 1e-12);  // symmetric
    EXPECT_NEAR(geh::geh(0, 50), 10.0, 1e-12);                // sqrt(2*2500/50)
}

TEST(Geh, RowUsesHourlyFlows) {
    // 50 observed, 75 simulated in 15 minutes = 200 and 300 veh/h: GEH sqrt(40), not sqrt(20).
    auto r = row("S", 'T', 900, 1800, 50, 75);
    EXPECT_DOUBLE_EQ(r.observed_hourly(), 200);
    EXPECT_DOUBLE_EQ(r.simulated_hourly(), 300);
    EXPECT_NEAR(r.geh(), 6.32456, 1e-5);
}

TEST(Geh, StatisticsOfTheHandCase) {
    auto s = geh::statistics(hand_case());
    EXPECT_EQ(s.movement_intervals, 4u);
    EXPECT_DOUBLE_EQ(s.share_geh5, 0.75);
    EXPECT_DOUBLE_EQ(s.share_geh3, 0.75);
    EXPECT_DOUBLE_EQ(s.share_geh10, 1.0);
    EXPECT_NEAR(s.mean_geh, (6.32456 + 2.10819) / 4, 1e-4);  // 2.1082
    EXPECT_NEAR(s.max_geh, 6.32456, 1e-5);
    // Total: 175 observed and 195 simulated over 0.5 h = 350 and 390 veh/h; GEH sqrt(3200/740).
    EXPECT_NEAR(s.total_observed_hourly, 350, 1e-9);
    EXPECT_NEAR(s.total_simulated_hourly, 390, 1e-9);
    EXPECT_NEAR(s.total_geh, 2.07950, 1e-5);
    // x = 400 200 100 0, y = 400 300 80 0: Sxx = 87500, Sxy = 91500, Syy = 104300.
    EXPECT_NEAR(s.slope, 91500.0 / 87500.0, 1e-9);  // 1.045714
    EXPECT_NEAR(s.intercept, 195 - 1.0457142857 * 175, 1e-6);
    EXPECT_NEAR(s.r_squared, 0.917381, 1e-6);
    EXPECT_NEAR(s.rmse, std::sqrt(2600.0), 1e-9);  // residuals 0, 100, -20, 0 veh/h
}

TEST(Geh, StatisticsIgnoreWholePeriodRowsAndFilterBySite) {
    auto rows = hand_case();
    auto whole = row("S", 'T', 0, 1800, 150, 175);
    whole.whole_period = true;
    rows.push_back(whole);
    rows.push_back(row("Other", 'T', 0, 900, 10, 90));  // GEH 11.3 at another site
    EXPECT_EQ(geh::statistics(rows).movement_intervals, 5u);
    auto s = geh::statistics(rows, "S");
    EXPECT_EQ(s.movement_intervals, 4u);
    EXPECT_DOUBLE_EQ(s.share_geh5, 0.75);
    EXPECT_DOUBLE_EQ(geh::statistics(rows, "Other").share_geh10, 0.0);
}

TEST(Geh, CompareAveragesSeedsAndAddsWholePeriodRows) {
    movements::MovementTable table;
    table.rows.push_back({"S", "J", "NB", 'T', "a", "b", 's', 150});
    table.rows.push_back({"S", "J", "EB", 'L', "c", "d", 'l', 5});  // counted only outside the period
    counts::Table counts;
    counts.rows.push_back({"S", "NB", 'T', 0, 900, 100, 2});
    counts.rows.push_back({"S", "NB", 'T', 900, 1800, 50, 3});
    counts.rows.push_back({"S", "NB", 'T', 1800, 2700, 70, 4});  // outside [0, 1800)
    counts.rows.push_back({"S", "EB", 'L', 1800, 2700, 5, 5});
    geh::SimulatedCounts one, two;
    one.counts[{"a", "b"}][{0, 900}] = 90;
    one.counts[{"a", "b"}][{900, 1800}] = 70;
    two.counts[{"a", "b"}][{0, 900}] = 110;
    two.counts[{"a", "b"}][{900, 1800}] = 80;
    auto rows = geh::compare(table, crossroads::counts::select_period(counts, {0.0, 1800.0}), {one, two});
    ASSERT_EQ(rows.size(), 3u);  // two intervals + the whole period; EB L has nothing inside
    EXPECT_DOUBLE_EQ(rows[0].simulated, 100);
    EXPECT_NEAR(rows[0].simulated_sd, std::sqrt(200.0), 1e-9);  // sample sd of 90, 110
    EXPECT_DOUBLE_EQ(rows[1].simulated, 75);
    EXPECT_TRUE(rows[2].whole_period);
    EXPECT_DOUBLE_EQ(rows[2].observed, 150);
    EXPECT_DOUBLE_EQ(rows[2].simulated, 175);
    EXPECT_DOUBLE_EQ(rows[2].begin, 0);
    EXPECT_DOUBLE_EQ(rows[2].end, 1800);
}

TEST(Geh, AcceptanceSaysWhichCriterionFailed) {
    auto s = geh::statistics(hand_case());
    geh::Acceptance a;  // 85% and total GEH < 5
    auto v = geh::judge(s, a);
    EXPECT_FALSE(v.passed);
    ASSERT_EQ(v.failures.size(), 1u);
    EXPECT_NE(v.failures[0].find("75.0%"), std::string::npos) << v.failures[0];
    a.min_share_geh5 = 0.75;
    EXPECT_TRUE(geh::judge(s, a).passed);
    a.max_total_geh = 2.0;  // the total's GEH is 2.08
    v = geh::judge(s, a);
    ASSERT_EQ(v.failures.size(), 1u);
    EXPECT_NE(v.failures[0].find("total"), std::string::npos);
}
