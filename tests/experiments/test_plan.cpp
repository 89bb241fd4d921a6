// The experiments' plan: demand grid, policies from a folder, cells and the counted demand.
#include "experiments/plan.hpp"

#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;
using namespace crossroads::experiments;
namespace fs = std::filesystem;

TEST(Plan, ScalesStartAt150VehPerHourWhenTheDemandIsKnown) {
    Settings s = full_settings();
    PackInfo p;
    p.junctions = {{"J", "I", 1200.0}};
    auto scales = map_scales(s, p);
    ASSERT_EQ(scales.size(), 8u);
    EXPECT_DOUBLE_EQ(scales.front(), 0.125);  // 150 / 1200
    EXPECT_DOUBLE_EQ(scales.back(), 2);
    p.junctions[0].demand_vph.reset();  // no counts: the fractions alone
    EXPECT_EQ(map_scales(s, p).size(), 7u);
}

TEST(Plan, EveryFileInThePoliciesFolderJoinsGoAndQueue) {
    auto dir = test::scratch_dir("experiments-policies");
    write_file_atomic(dir / "b.json", "{}");
    write_file_atomic(dir / "a.json", "{}");
    write_file_atomic(dir / ".hidden", "");
    auto p = rv_policies(dir);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p[0], "go");
    EXPECT_EQ(p[1], "queue");
    EXPECT_EQ(p[2], "mlp:" + (dir / "a.json").string());
    EXPECT_EQ(rv_policies(dir / "missing").size(), 2u);
}

// What `make train` ships (data/policies/NAME/policy.pt with its record) and a bare TorchScript
// file join as torch: policies; the record's json beside policy.pt is not taken for weights.
TEST(Plan, TrainedPoliciesJoinAsTorchPolicies) {
    auto dir = test::scratch_dir("experiments-torch-policies");
    fs::create_directories(dir / "dqn");
    write_file_atomic(dir / "dqn" / "policy.pt", "x");
    write_file_atomic(dir / "dqn" / "train.json", "{}");
    write_file_atomic(dir / "small.pt", "x");
    auto p = rv_policies(dir);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p[2], "torch:" + (dir / "dqn" / "policy.pt").string());
    EXPECT_EQ(p[3], "torch:" + (dir / "small.pt").string());
}

TEST(Plan, CellsNeedingTheCongestedDemandWaitForIt) {
    PlanInput in;
    in.settings = quick_settings();
    PackInfo p;
    p.name = "cross";
    p.dir = "packs/cross";
    p.junctions = {{"C", "C", std::nullopt}};
    in.packs = {p};
    in.rv_policies = {"go"};
    in.runs = "runs";
    auto probe = probe_cells(in);
    ASSERT_EQ(probe.size(), 6u);  // 3 modes x 2 demands
    EXPECT_EQ(probe[0].name, "cross/map-notl-allway-x0.5");
    EXPECT_EQ(probe[0].config.out, std::filesystem::path("runs/cross/map-notl-allway-x0.5"));
    size_t before = main_cells(in).size();
    EXPECT_EQ(before, 6u + 4u);  // map-rv for 3 modes x 2 demands, V2V 2 ranges x 2 PERs
    in.congested_scale["cross"] = 2;
    auto cells = main_cells(in);
    EXPECT_EQ(cells.size(), before + 6u);  // table3, table3-right, table3-notl, blackout, one drop, drop-notl
    EXPECT_EQ(cells[0].experiment, Experiment::table3);  // the tables first, the map grid last
    EXPECT_EQ(cells.back().experiment, Experiment::map_rv);
    EXPECT_EQ(cells[0].config.policies, (std::vector<std::string>{"tl", "go"}));
    EXPECT_DOUBLE_EQ(cells[0].config.demand_scale, 2);
    EXPECT_FALSE(cells[0].config.control_right);
    EXPECT_EQ(cells[1].experiment, Experiment::table3_right);  // the RV policies alone, right turns controlled
    EXPECT_EQ(cells[1].config.policies, (std::vector<std::string>{"go"}));
    EXPECT_TRUE(cells[1].config.control_right);
    EXPECT_EQ(cells[3].config.blackout_at, 100);
    EXPECT_EQ(cells[3].config.warmup, 60);
}

TEST(Plan, CountedFlowIsPerHourOverTheSimulatedWindow) {
    auto dir = test::scratch_dir("experiments-counts");
    write_file_atomic(dir / "counts.csv",
                      "intersection,approach,movement,begin,end,count\n"
                      "A,NB,T,16:00,16:15,30\nA,NB,L,16:00,16:15,10\nA,NB,T,16:15,16:30,60\nA,NB,T,16:30,16:45,999\n");
    auto flow = counted_flow_vph(dir / "counts.csv", 1350);  // 22.5 min: half of the second interval
    EXPECT_NEAR(flow.at("A"), (40.0 + 30.0) * 3600.0 / 1350.0, 1e-9);
}
