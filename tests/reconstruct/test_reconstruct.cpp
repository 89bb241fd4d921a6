#include "reconstruct/reconstruct.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "demand/vehicles.hpp"
#include "geh/report.hpp"
#include "sumo/tools.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace crossroads;
using namespace crossroads::reconstruct;
namespace fs = std::filesystem;

namespace {

fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / name;
}

ReconstructConfig crossing_config(const fs::path& out) {
    ReconstructConfig config;
    config.map = fixture("crossing.osm.xml");
    config.counts = fixture("crossing_counts.csv");
    config.sites = fixture("crossing_sites_osm.csv");
    config.out = out;
    return config;
}

nlohmann::json read_json(const fs::path& path) {
    return nlohmann::json::parse(read_file(path));
}

}  // namespace

TEST(Reconstruct, ValidateRejectsBadCombinations) {
    fs::path dir = test::scratch_dir("reconstruct_validate");
    auto config = crossing_config(dir / "out");
    EXPECT_NO_THROW(validate(config));
    auto both = config;
    both.net_file = "x.net.xml";
    EXPECT_THROW(validate(both), UsageError);
    auto neither = config;
    neither.map.clear();
    EXPECT_THROW(validate(neither), UsageError);
    auto no_out = config;
    no_out.out.clear();
    EXPECT_THROW(validate(no_out), UsageError);
    auto period = config;
    period.begin = 3600;
    period.end = 1800;
    EXPECT_THROW(validate(period), UsageError);
    auto missing = config;
    missing.counts = dir / "nope.csv";
    EXPECT_THROW(validate(missing), UsageError);
    auto warmup_without_begin = config;
    warmup_without_begin.warmup = 900;
    EXPECT_THROW(validate(warmup_without_begin), UsageError);
    auto negative_warmup = config;
    negative_warmup.begin = 8 * 3600;
    negative_warmup.warmup = -1;
    EXPECT_THROW(validate(negative_warmup), UsageError);
    // Every number has its documented range (issue 12, finding 8).
    auto message = [](const ReconstructConfig& bad) {
        try {
            validate(bad);
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    auto penalty = config;
    penalty.demand.fit.penalty = -1;
    EXPECT_EQ(message(penalty), "--fit-penalty: expected a number from 0 to 100, got -1");
    auto saturation = config;
    saturation.saturation_flow = -100;
    EXPECT_EQ(
        message(saturation),
        "--saturation-flow: expected 0 (SUMO's default drivers) or a number from 300 to 3600 veh/h per lane, got -100");
    saturation.saturation_flow = 0;
    EXPECT_EQ(message(saturation), "accepted");
    saturation.saturation_flow = 1900;
    EXPECT_EQ(message(saturation), "accepted");
    auto seed = config;
    seed.demand.seed = -5;
    EXPECT_EQ(message(seed), "--seed: expected a whole number from 0 to 2147483647, got -5");
    auto rounds = config;
    rounds.calibrate_rounds = 1000;
    EXPECT_EQ(message(rounds), "--calibrate: expected a whole number from 0 to 20, got 1000");
    auto radius = config;
    radius.snap_radius = 0;
    EXPECT_EQ(message(radius), "--snap-radius: expected a number from 0.1 to 1000, got 0");
}

TEST(Reconstruct, AWarmupAddsDemandBeforeThePeriodButNoCounts) {
    // The crossing's counts cover 08:00-08:30; the period is 08:15-08:30 after a 15 min warm-up.
    fs::path dir = test::scratch_dir("reconstruct_warmup");
    auto config = crossing_config(dir / "out");
    config.begin = 8 * 3600 + 900;
    config.end = 8 * 3600 + 1800;
    config.warmup = 900;
    auto result = run(config);
    auto counts = counts::read_counts(result.paths.counts());
    ASSERT_FALSE(counts.rows.empty());
    for (const auto& r : counts.rows) EXPECT_GE(r.begin, 8 * 3600 + 900) << r.line;
    auto routes = demand::read_routes(result.paths.routes());
    long warmup = routes.vehicles_between(8 * 3600, 8 * 3600 + 900),
         period = routes.vehicles_between(8 * 3600 + 900, 8 * 3600 + 1800);
    EXPECT_GT(warmup, 0);
    EXPECT_GT(period, 0);
    EXPECT_EQ(static_cast<size_t>(warmup + period), routes.vehicles.size());
    // The GEH report simulates the warm-up and compares only the period.
    geh::GehReportConfig report_config;
    report_config.scenario = result.paths.dir;
    auto report = geh::evaluate(report_config);
    EXPECT_DOUBLE_EQ(report.begin, 8 * 3600 + 900);
    EXPECT_DOUBLE_EQ(report.warmup_vehicles, static_cast<double>(warmup));
    EXPECT_DOUBLE_EQ(report.route_vehicles, static_cast<double>(period));
    for (const auto& row : report.rows) EXPECT_GE(row.begin, 8 * 3600 + 900);
    double first_depart = routes.vehicles.front().depart;
    EXPECT_LT(first_depart, 8 * 3600 + 900);
    EXPECT_NE(read_file(result.paths.dir / "scenario.sumocfg")
                  .find("<begin value=\"" + std::to_string(static_cast<long>(std::floor(first_depart))) + "\"/>"),
              std::string::npos);
    // The same period without a warm-up has no vehicles before 08:15.
    config.out = dir / "cold";
    config.warmup = 0;
    auto cold = demand::read_routes(run(config).paths.routes());
    EXPECT_EQ(cold.vehicles_between(0, 8 * 3600 + 900), 0);
    EXPECT_EQ(cold.vehicles_between(8 * 3600 + 900, 8 * 3600 + 1800), period);
}

TEST(Reconstruct, StagesOnTheCrossing) {
    fs::path dir = test::scratch_dir("reconstruct_stages");
    auto config = crossing_config(dir / "out");
    Inputs inputs = load_inputs(config);
    EXPECT_EQ(inputs.counts.intersections(), std::vector<std::string>{"X1"});
    ASSERT_EQ(inputs.sites.sites.size(), 1u);

    auto build = prepare_network(config, dir / "net.net.xml");
    EXPECT_EQ(build.format, mapbuild::MapFormat::osm);
    net::Network net = net::Network::load(dir / "net.net.xml");
    auto sites = resolve_sites(net, inputs, config);
    ASSERT_EQ(sites.size(), 1u);
    EXPECT_EQ(sites[0].junction, "1");  // the OSM signal node

    auto table = movements::map_movements(net, inputs.counts, sites);
    // 14 counted movements (12 turns + NB U + WB U), all on the network; Unassigned was dropped.
    EXPECT_EQ(table.rows.size(), 14u);
    EXPECT_TRUE(table.unmatched.empty());
    ASSERT_EQ(table.summary.size(), 1u);
    EXPECT_DOUBLE_EQ(table.summary[0].counted, 651.0);  // 217 per interval x (1 + 2)
    EXPECT_DOUBLE_EQ(table.summary[0].share(), 1.0);
    // Northbound arrives from the south leg (Cross Street) and turns left onto Main Street west.
    const auto* nbl = table.find({"X1", "NB", 'L'});
    ASSERT_NE(nbl, nullptr);
    EXPECT_EQ(net.find_edge(nbl->from_edge)->name, "Cross Street");
    EXPECT_EQ(net.find_edge(nbl->to_edge)->name, "Main Street");
    EXPECT_LT(net.find_edge(nbl->to_edge)->shape.back().x, net.find_junction("1")->position.x - 100);
    EXPECT_DOUBLE_EQ(nbl->observed_total, 15.0);

    auto log = reconstruct_log(table, sites, inputs.counts, inputs.counts.warnings);
    ASSERT_EQ(log["intersections"].size(), 1u);
    EXPECT_EQ(log["intersections"][0]["junction"], "1");
    EXPECT_DOUBLE_EQ(log["intersections"][0]["share_mapped"].get<double>(), 1.0);
    // The Unassigned vehicles (40 + 80) are named in a warning.
    bool named = false;
    for (const auto& w : log["warnings"]) named |= w.get<std::string>().find("120") != std::string::npos;
    EXPECT_TRUE(named) << log["warnings"].dump();
    EXPECT_NE(summary_text(table).find("X1 junction 1: 100.00% of 651 counted vehicles mapped, 0 unmatched"),
              std::string::npos)
        << summary_text(table);
}

TEST(Reconstruct, RunWritesTheScenarioDirectory) {
    fs::path dir = test::scratch_dir("reconstruct_run");
    auto config = crossing_config(dir / "out");
    config.begin = 8 * 3600 + 15 * 60;  // the second interval only
    Result result = run(config);
    ScenarioPaths paths{dir / "out"};
    for (const auto& f : {paths.net(), paths.movements(), paths.counts(), paths.reconstruct_log(), paths.manifest()})
        EXPECT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no partial left
    auto movements = movements::read_csv(paths.movements());
    EXPECT_EQ(movements.rows.size(), 14u);
    double total = 0;
    for (const auto& r : movements.rows) total += r.observed_total;
    EXPECT_DOUBLE_EQ(total, 434.0);  // 217 x 2 in 08:15-08:30
    std::string counts = read_file(paths.counts());
    EXPECT_EQ(counts.find("08:00"), std::string::npos);  // the first interval was not used
    auto manifest = read_json(paths.manifest());
    EXPECT_EQ(manifest["inputs"]["counts"]["sha256"], sha256_file(fixture("crossing_counts.csv").string()));
    EXPECT_EQ(manifest["inputs"]["map"]["sha256"], sha256_file(fixture("crossing.osm.xml").string()));
    EXPECT_EQ(manifest["sumo_version"], sumo::version());
    EXPECT_EQ(manifest["options"]["begin"], "08:15");
    auto log = read_json(paths.reconstruct_log());
    EXPECT_DOUBLE_EQ(log["intersections"][0]["mapped"].get<double>(), 434.0);
}

TEST(Reconstruct, FailureLeavesNoDirectory) {
    fs::path dir = test::scratch_dir("reconstruct_failure");
    auto config = crossing_config(dir / "out");
    config.map = fixture("noroads.osm.xml");
    EXPECT_THROW(run(config), InputError);
    EXPECT_TRUE(fs::is_empty(dir));
    config.map = fixture("crossing.osm.xml");
    config.netconvert_options = {"--no-such-option"};
    EXPECT_THROW(run(config), ToolError);
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Reconstruct, ExistingOutputIsReplacedOnlyOnSuccess) {
    fs::path dir = test::scratch_dir("reconstruct_replace");
    write_file_atomic(dir / "out" / "old.txt", "old");
    auto config = crossing_config(dir / "out");
    // Not a reconstruct output (no marker): refused before any work, and kept (issue 12).
    EXPECT_THROW(run(config), UsageError);
    EXPECT_TRUE(fs::exists(dir / "out" / "old.txt"));
    write_file_atomic(dir / "out" / kMarkerFile, "crossroads reconstruct\n");  // a previous output
    config.map = fixture("noroads.osm.xml");
    EXPECT_THROW(run(config), InputError);
    EXPECT_TRUE(fs::exists(dir / "out" / "old.txt"));  // untouched by the failed run
    config.map = fixture("crossing.osm.xml");
    run(config);
    EXPECT_FALSE(fs::exists(dir / "out" / "old.txt"));
    EXPECT_TRUE(fs::exists(dir / "out" / "movements.csv"));
}

TEST(Reconstruct, ExistingNetFromNewerSumoLoadsAfterwards) {
    fs::path dir = test::scratch_dir("reconstruct_newer_net");
    ReconstructConfig config;
    config.net_file = fixture("cross_sumo120.net.xml");
    config.counts = fixture("crossing_counts.csv");
    config.sites = fixture("cross_sites.csv");
    config.out = dir / "out";
    // The map's lanes as given (the counts warrant left bays on EB and WB, signals/counted.hpp),
    // so that the vehicle classes are all that may differ.
    config.keep_map_lanes = true;
    // SUMO 1.15 refuses the given file ...
    EXPECT_THROW(sumo::run_tool("sumo", {"-n", config.net_file.string(), "-e", "1"}), ToolError);
    Result result = run(config);
    ASSERT_EQ(result.movements.summary.size(), 1u);
    EXPECT_DOUBLE_EQ(result.movements.summary[0].share(), 1.0);
    // ... and loads the one in DIR, which differs from it only in the vClass lists.
    ScenarioPaths paths{dir / "out"};
    EXPECT_NO_THROW(sumo::run_tool("sumo", {"-n", paths.net().string(), "-e", "1"}));
    std::string given = read_file(config.net_file), written = read_file(paths.net());
    EXPECT_EQ(std::count(given.begin(), given.end(), '\n'), std::count(written.begin(), written.end(), '\n'));
    EXPECT_EQ(written.find("subway"), std::string::npos);
    EXPECT_NE(written.find("disallow=\"pedestrian\""), std::string::npos);
}
