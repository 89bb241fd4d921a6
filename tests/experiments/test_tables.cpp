// The paper's tables from hand-made eval results: what each number is made of.
#include "experiments/tables.hpp"

#include <gtest/gtest.h>

using namespace crossroads;
using namespace crossroads::experiments;

namespace {

PackInfo pack() {
    PackInfo p;
    p.name = "p";
    p.junctions = {{"J1", "I", 1000.0}, {"J2", "II", 500.0}};
    return p;
}

eval::ResultRow row(const std::string& policy, double rate, long seed, const std::string& junction, double waiting,
                    double speed) {
    eval::ResultRow r;
    r.policy = policy;
    r.rv_rate = rate;
    r.seed = seed;
    r.intersection = junction;
    r.stream = "all";
    r.avg_waiting_time = waiting;
    r.mean_speed = speed;
    return r;
}

CellResults cell(Experiment e, double scale, eval::LightsOff mode, std::vector<eval::ResultRow> rows) {
    CellResults c;
    c.cell.experiment = e;
    c.cell.pack = "p";
    c.cell.config.demand_scale = scale;
    c.cell.config.notl = mode;
    c.results.rows = std::move(rows);
    return c;
}

}  // namespace

TEST(Tables, MapPointsAverageSeedsPerJunction) {
    auto points = map_points({cell(
        Experiment::map_notl, 0.5, eval::LightsOff::allway,
        {row("notl", 0, 42, "J1", 10, 2.0), row("notl", 0, 43, "J1", 20, 0.5), row("notl", 0, 42, "all", 99, 9)})});
    ASSERT_EQ(points.size(), 1u);  // the scenario-wide row is not a junction
    EXPECT_EQ(points[0].mode, "allway");
    EXPECT_DOUBLE_EQ(points[0].speed, 1.25);
    EXPECT_DOUBLE_EQ(points[0].waiting, 15);
    EXPECT_EQ(points[0].seeds, 2);
    EXPECT_FALSE(points[0].congested());
}

TEST(Tables, OnsetIsTheLowestCongestedScaleAtTheReferenceJunction) {
    auto mode = eval::LightsOff::allway;
    std::vector<CellResults> cells{
        cell(Experiment::map_notl, 0.25, mode, {row("notl", 0, 42, "J1", 1, 3.0), row("notl", 0, 42, "J2", 1, 0.2)}),
        cell(Experiment::map_notl, 0.5, mode, {row("notl", 0, 42, "J1", 1, 0.9)}),
        cell(Experiment::map_notl, 1, mode, {row("notl", 0, 42, "J1", 1, 0.4)}),
        cell(Experiment::map_rv, 0.5, mode, {row("go", 0.05, 42, "J1", 1, 0.8), row("go", 0.2, 42, "J1", 1, 1.5)}),
        cell(Experiment::map_rv, 0.25, mode, {row("go", 0.05, 42, "J1", 1, 5)}),
        cell(Experiment::map_rv, 1, mode, {row("go", 0.05, 42, "J1", 1, 0.1), row("go", 1, 42, "J1", 1, 0.7)})};
    auto points = map_points(cells);
    PackInfo p = pack();  // reference: J1 (the largest demand), so J2's jam at 0.25 does not count
    EXPECT_EQ(congestion_onset(points, p, "allway"), 0.5);
    EXPECT_EQ(congestion_onset(points, p, "priority"), std::nullopt);
    auto cd = congested_demand(points, p, {0.25, 0.5, 1});
    EXPECT_TRUE(cd.found);
    EXPECT_DOUBLE_EQ(cd.scale, 0.5);
    EXPECT_EQ(p.demand_at(cd.scale), 500.0);
    auto free = free_rates(points, p);
    ASSERT_EQ(free.size(), 3u);    // scales 0.25, 0.5, 1 for go under allway
    EXPECT_EQ(free[0].rate, 0.0);  // notl is free there already
    EXPECT_EQ(free[1].rate, 0.2);  // 5% is not enough, 20% is
    EXPECT_EQ(free[2].rate, std::nullopt);
}

TEST(Tables, Table3ReducesAgainstTlAtTheSameRateAndNotlAtFull) {
    std::vector<CellResults> cells{
        cell(Experiment::table3, 1, eval::LightsOff::allway,
             {row("tl", 1, 42, "J1", 20, 1), row("tl", 1, 43, "J1", 40, 1), row("go", 1, 42, "J1", 10, 1),
              row("go", 1, 43, "J1", 30, 1), row("tl", 0.5, 42, "J1", 20, 1), row("go", 0.5, 42, "J1", 30, 1)}),
        cell(Experiment::table3_notl, 1, eval::LightsOff::allway,
             {row("notl", 1, 42, "J1", 100, 1), row("notl", 1, 43, "J1", 60, 1)})};
    auto right = cell(Experiment::table3_right, 1, eval::LightsOff::allway, {row("go", 1, 42, "J1", 5, 1)});
    right.cell.config.control_right = true;
    cells.push_back(right);
    auto t = table3(cells, {pack()});
    ASSERT_EQ(t.size(), 5u);
    // Sorted by (pack, junction, policy, streams, baseline, rate).
    for (int i = 0; i < 3; ++i) EXPECT_EQ(t[i].streams, 8);
    EXPECT_EQ(t[0].baseline, "notl");
    EXPECT_DOUBLE_EQ(t[0].reduction, (90.0 + 50.0) / 2);  // 100 -> 10 and 60 -> 30
    EXPECT_NEAR(t[0].spread, 28.284, 1e-3);
    EXPECT_EQ(t[0].label, "I");
    EXPECT_EQ(t[1].baseline, "tl");
    EXPECT_DOUBLE_EQ(t[1].rate, 0.5);
    EXPECT_DOUBLE_EQ(t[1].reduction, -50);  // 20 -> 30: longer waits are a negative reduction
    EXPECT_DOUBLE_EQ(t[2].reduction, (50.0 + 25.0) / 2);
    EXPECT_EQ(t[2].seeds, 2);
    EXPECT_DOUBLE_EQ(t[2].baseline_waiting, 30);
    // The 12-stream run is held against the same tl and notl runs (seed 42 only).
    EXPECT_EQ(t[3].streams, 12);
    EXPECT_EQ(t[3].baseline, "notl");
    EXPECT_DOUBLE_EQ(t[3].reduction, 95);  // 100 -> 5
    EXPECT_EQ(t[4].baseline, "tl");
    EXPECT_DOUBLE_EQ(t[4].reduction, 75);  // 20 -> 5
    EXPECT_EQ(t[4].seeds, 1);
}

TEST(Tables, V2VErrorIsTheMeanOverMeasuredSteps) {
    CellResults c;
    c.cell.experiment = Experiment::v2v;
    c.cell.pack = "p";
    c.cell.config.v2v = "short";
    c.cell.config.per = 0.2;
    c.cell.config.warmup = 2;
    for (long k = 0; k < 5; ++k) {
        eval::SeriesRow s;
        s.step = k;
        s.queue_error = k < 2 ? 1000.0 : 10.0 * k;  // the warm-up is left out
        if (k != 4) s.waiting_error = 5.0;
        c.results.series.push_back(s);
    }
    auto v = v2v_points({c});
    ASSERT_EQ(v.size(), 1u);
    EXPECT_DOUBLE_EQ(*v[0].queue_error, 30);
    EXPECT_DOUBLE_EQ(*v[0].waiting_error, 5);
    EXPECT_EQ(v[0].range, "short");
}
