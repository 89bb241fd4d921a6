// The quick paper run end to end on the tiny committed pack (one junction "C", no counts, so
// the demand axis is the demand scale): every output is written and its figures are the ones
// these seeded runs give.
#include "experiments/experiments.hpp"

#include "core/output.hpp"
#include "core/text.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>

using namespace crossroads;

namespace {

// CSV rows as maps column -> value (test::naive_csv_fields).
std::vector<std::map<std::string, std::string>> read_rows(const std::filesystem::path& path) {
    auto lines = split(read_file(path), '\n');
    std::vector<std::map<std::string, std::string>> rows;
    auto header = test::naive_csv_fields(lines.at(0));
    for (size_t i = 1; i < lines.size(); ++i) {
        if (trim(lines[i]).empty()) continue;
        auto fields = test::naive_csv_fields(lines[i]);
        std::map<std::string, std::string> row;
        for (size_t k = 0; k < header.size() && k < fields.size(); ++k) row[header[k]] = fields[k];
        rows.push_back(row);
    }
    return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
    return std::stod(row.at(column));
}

}  // namespace

TEST(PaperQuick, WritesEveryTableAndPlotWithTheirFigures) {
    auto dir = test::scratch_dir("paper-quick");
    // A copy of the pack with a mix.json, so that a rebuilt pack can be told from this one.
    const auto pack = dir / "cross";
    std::filesystem::copy(test::source_dir() / "tests" / "eval" / "packs" / "cross", pack,
                          std::filesystem::copy_options::recursive);
    write_file_atomic(pack / "mix.json", "{\"seed\": 42}\n");
    experiments::PaperConfig c;
    c.packs = {pack};
    c.out = dir / "paper";
    c.runs = dir / "runs";
    c.quick = true;
    c.jobs = 2;
    c.eval_program = std::filesystem::path(CROSSROADS_BIN_DIR) / "eval";
    experiments::run(c);
    for (const char* f : {"report.html", "table3.md", "summary.json", "map_cross_allway_go.svg", "blackout_cross.svg",
                          "drop_cross.svg", "v2v_error_cross.svg"})
        EXPECT_TRUE(std::filesystem::exists(c.out / f)) << f;

    // The congested demand: allway notl already congests at the grid's lowest demand (x0.5).
    auto congested = read_rows(c.out / "congested_demand.csv");
    ASSERT_EQ(congested.size(), 3u);
    EXPECT_EQ(congested[0].at("mode"), "allway");
    EXPECT_DOUBLE_EQ(number(congested[0], "congested_demand_scale"), 0.5);
    EXPECT_DOUBLE_EQ(number(congested[0], "notl_onset_scale"), 0.5);
    EXPECT_DOUBLE_EQ(number(congested[1], "notl_onset_scale"), 2);  // priority only at x2

    // Table 3 at that demand: go with 100% RVs, on 8 streams and on 12, waits far less than notl
    // and than tl.
    int checked = 0;
    for (const auto& r : read_rows(c.out / "table3.csv")) {
        if (r.at("policy") != "go" || r.at("rv_rate") != "1") continue;
        EXPECT_GT(number(r, "reduction_percent"), 50) << r.at("baseline");
        EXPECT_LT(number(r, "avg_waiting_time"), number(r, "baseline_avg_waiting_time"));
        ++checked;
    }
    EXPECT_EQ(checked, 4);

    // Blackout: with 50% RVs under go the zones stay faster than without RVs.
    std::map<std::string, double> after;
    for (const auto& r : read_rows(c.out / "events.csv"))
        if (r.at("experiment") == "blackout" && r.at("policy") == "go")
            after[r.at("rv_rate")] = number(r, "mean_speed_zone_after");
    ASSERT_EQ(after.size(), 2u);
    EXPECT_GT(after.at("0.5"), after.at("0"));

    // V2V: the waiting-time error grows with the packet error rate and with the hops.
    std::map<std::string, double> waiting_error;
    for (const auto& r : read_rows(c.out / "v2v_error.csv"))
        waiting_error[r.at("range") + "@" + r.at("per")] = number(r, "waiting_error_percent");
    ASSERT_EQ(waiting_error.size(), 4u);
    EXPECT_GT(waiting_error.at("long@0.2"), waiting_error.at("long@0"));
    EXPECT_GT(waiting_error.at("short@0.2"), waiting_error.at("short@0"));
    EXPECT_GT(waiting_error.at("short@0.2"), waiting_error.at("long@0.2"));

    // A second run keeps every finished cell and writes the same report.
    auto table = read_file(c.out / "table3.csv");
    const auto cell = c.runs / "cross" / "table3-x0.5" / "summary.json";
    ASSERT_TRUE(std::filesystem::exists(cell));
    const auto written = std::filesystem::last_write_time(cell);
    auto inputs = nlohmann::json::parse(read_file(cell))["config"]["inputs"];
    EXPECT_EQ(inputs.value((pack / "mix.json").string(), ""), sha256_file((pack / "mix.json").string()));
    experiments::run(c);
    EXPECT_EQ(read_file(c.out / "table3.csv"), table);
    EXPECT_EQ(std::filesystem::last_write_time(cell), written);

    // The pack rebuilt (its mix.json rewritten): its cells run again, for the pack as it is.
    write_file_atomic(pack / "mix.json", "{\"seed\": 43}\n");
    experiments::run(c);
    inputs = nlohmann::json::parse(read_file(cell))["config"]["inputs"];
    EXPECT_EQ(inputs.value((pack / "mix.json").string(), ""), sha256_file((pack / "mix.json").string()));
}
