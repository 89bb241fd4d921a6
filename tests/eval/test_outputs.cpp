#include "eval/results.hpp"
#include "eval/runner.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace crossroads;
using namespace crossroads::eval;
namespace fs = std::filesystem;

namespace {

fs::path pack(const std::string& name) {
    return test::source_dir() / "tests" / "eval" / "packs" / name;
}

Results two_seed_results() {
    Results r;
    for (long seed : {1L, 2L}) {
        ResultRow row;
        row.policy = "go";
        row.rv_rate = 1.0;
        row.seed = seed;
        row.intersection = "all";
        row.stream = "all";
        row.vehicles = 100;
        row.avg_waiting_time = seed == 1 ? 10.0 : 14.0;
        row.throughput_vph = 1200;
        row.mean_speed = 6.5;
        row.conflict_rate = 0.05;
        r.rows.push_back(row);
        row.intersection = "C";
        row.stream = "S-C";
        row.conflict_rate.reset();
        r.rows.push_back(row);
        RunInfo info;
        info.policy = "go";
        info.rv_rate = 1.0;
        info.seed = seed;
        info.steps = 10;
        info.mean_speed_zone = 4;
        r.runs.push_back(info);
        for (long k = 0; k < 3; ++k)
            r.series.push_back({"go", 1.0, seed, k, 3, 1.5 * k, 4.0, 1.0, std::nullopt, std::nullopt});
    }
    return r;
}

}  // namespace

TEST(Outputs, CsvFilesRoundTrip) {
    auto r = two_seed_results();
    auto dir = test::scratch_dir("eval_roundtrip");
    write_file_atomic(dir / "results.csv", results_csv(r.rows));
    write_file_atomic(dir / "series.csv", series_csv(r.series));
    auto rows = read_results_csv(dir / "results.csv");
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[1].intersection, "C");
    EXPECT_EQ(rows[1].stream, "S-C");
    EXPECT_DOUBLE_EQ(rows[2].avg_waiting_time, 14.0);
    ASSERT_TRUE(rows[0].conflict_rate);
    EXPECT_DOUBLE_EQ(*rows[0].conflict_rate, 0.05);
    EXPECT_FALSE(rows[1].conflict_rate);
    auto series = read_series_csv(dir / "series.csv");
    ASSERT_EQ(series.size(), 6u);
    EXPECT_DOUBLE_EQ(series[2].avg_waiting_time, 3.0);
    EXPECT_EQ(read_file(dir / "results.csv").substr(0, 22), "policy,rv_rate,seed,in");
}

TEST(Outputs, MalformedCsvNamesLineAndColumn) {
    auto dir = test::scratch_dir("eval_badcsv");
    write_file_atomic(
        dir / "results.csv",
        "policy,rv_rate,seed,intersection,stream,vehicles,avg_waiting_time,throughput_vph,mean_speed,"
        "conflict_rate,collisions,teleports,collisions_foe_links,collisions_junction_other,collisions_lane\n"
        "go,1,42,all,all,ten,1,1,1,,0,0,0,0,0\n");
    try {
        read_results_csv(dir / "results.csv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.field(), "vehicles");
    }
    write_file_atomic(dir / "series.csv", "step,vehicles\n");
    EXPECT_THROW(read_series_csv(dir / "series.csv"), InputError);
}

TEST(Outputs, SummaryHasMeanAndSpreadOverSeeds) {
    auto j = nlohmann::json::parse(summary_json(two_seed_results(), R"({"scenario":"x"})"));
    EXPECT_EQ(j["format"], "crossroads-eval-summary");
    EXPECT_EQ(j["config"]["scenario"], "x");
    ASSERT_EQ(j["aggregates"].size(), 1u);
    const auto& g = j["aggregates"][0];
    EXPECT_EQ(g["seeds"], 2);
    EXPECT_DOUBLE_EQ(g["avg_waiting_time"]["mean"].get<double>(), 12.0);
    // sample standard deviation of {10, 14}
    EXPECT_NEAR(g["avg_waiting_time"]["spread"].get<double>(), 2.8284271, 1e-6);
    EXPECT_EQ(j["runs"].size(), 2u);
}

TEST(Outputs, WritesTheDirectoryWholeAndReadsItBack) {
    auto dir = test::scratch_dir("eval_outputs") / "out";
    {
        OutputClaim claim(dir, "eval");
        StagingDir staging(claim);
        write_outputs(staging, two_seed_results(), "{}", "t");
    }
    for (const char* f : {"results.csv", "series.csv", "summary.json", "report.html"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    auto html = read_file(dir / "report.html");
    EXPECT_NE(html.find("<svg"), std::string::npos);
    EXPECT_NE(html.find("Average waiting time against RV rate"), std::string::npos);
    auto back = read_outputs(dir);
    EXPECT_EQ(back.rows.size(), 4u);
    EXPECT_EQ(back.series.size(), 6u);
    ASSERT_EQ(back.runs.size(), 2u);
    EXPECT_EQ(back.runs[1].seed, 2);
    EXPECT_THROW(read_outputs(dir.parent_path() / "nothing"), InputError);
}

TEST(Outputs, EventRunsGetTheTimePlot) {
    auto r = two_seed_results();
    r.runs[0].event = "blackout";
    r.runs[0].event_step = 1;
    auto html = report_html(r, "t");
    EXPECT_NE(html.find("blackout at step 1"), std::string::npos);
}

TEST(Pack, MissingRateFolderListsTheRates) {
    try {
        rate_config(pack("cross"), 0.33);
        FAIL();
    } catch (const InputError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("rv-033"), std::string::npos) << m;
        EXPECT_NE(m.find("the rates 0, 0.5, 1"), std::string::npos) << m;
    }
    EXPECT_EQ(rate_config(pack("cross"), 0.5).filename(), "scenario.sumocfg");
    EXPECT_EQ(pack_rates(pack("cross")), (std::vector<double>{0, 0.5, 1}));
}

// 0.201 is no rate of any pack: refused, listing the pack's rates, instead of running rv-020
// (issue 12, finding 8).
TEST(Pack, ARateThatIsNoWholePercentIsRefused) {
    try {
        rate_config(pack("cross"), 0.501);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.detail(),
                  "--rv-rate 0.501 is not a whole percent, so not a rate of the pack (its folders are rv-000 ... "
                  "rv-100); the pack has the rates 0, 0.5, 1");
    }
}

// A flows.rou.xml cut mid-file: SUMO would run the part before the cut and exit 0 (issue 12,
// finding 5). check_inputs refuses it, naming the file and the line.
TEST(Pack, ATruncatedRouteFileIsAnInputError) {
    fs::path copy = test::scratch_dir("eval-truncated") / "cross";
    fs::copy(pack("cross"), copy, fs::copy_options::recursive);
    fs::path flows = copy / "rv-050" / "flows.rou.xml";
    std::string text = read_file(flows);
    write_file_atomic(flows, text.substr(0, text.size() / 2));
    EvalConfig c;
    c.scenario = copy;
    c.policies = {"tl"};
    c.rv_rates = {0, 0.5};
    try {
        check_inputs(c);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), flows.string());
        EXPECT_GT(e.line(), 1);
        EXPECT_NE(e.detail().find("not well-formed XML"), std::string::npos) << e.detail();
    }
    c.rv_rates = {0};
    EXPECT_NO_THROW(check_inputs(c));
}

TEST(Pack, NoControllableJunctionIsAnInputError) {
    EvalConfig c;
    c.scenario = pack("straight");
    c.policies = {"go"};
    c.rv_rates = {1};
    c.out = "x";
    try {
        check_inputs(c);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no controllable junction"), std::string::npos) << e.what();
        EXPECT_NE(e.file().find("net.net.xml"), std::string::npos);
    }
    c.scenario = pack("cross");
    EXPECT_EQ(check_inputs(c), std::vector<std::string>{"C"});
    c.policies = {"mlp:/nonexistent/weights.json"};
    EXPECT_THROW(check_inputs(c), InputError);
}

TEST(Pack, JunctionsToControl) {
    EvalConfig c;
    c.scenario = pack("cross");
    c.policies = {"go"};
    c.rv_rates = {1};
    c.out = "x";
    c.junctions = "all";
    EXPECT_EQ(check_inputs(c), std::vector<std::string>{"C"});
    c.junctions = "C";
    EXPECT_EQ(check_inputs(c), std::vector<std::string>{"C"});
    c.junctions = "N";  // a dead end: named, refused with the reason
    try {
        check_inputs(c);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "junction");
        EXPECT_NE(std::string(e.what()).find("'N' cannot be controlled"), std::string::npos) << e.what();
    }
}
