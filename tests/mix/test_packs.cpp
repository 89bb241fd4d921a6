// The authored pack inputs (data/demo, data/generated) and the demo pack end to end:
// reconstruct -> mix -> plain sumo, counting the vehicles SUMO inserts by type.
#include "mix/mix.hpp"

#include "core/errors.hpp"
#include "core/scenario.hpp"
#include "counts/counts.hpp"
#include "demand/vehicles.hpp"
#include "sumo/tools.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <cmath>
#include <map>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {
// Vehicles of one site, approach and turn over the whole table.
double volume(const counts::Table& t, const std::string& site, const std::string& approach, char movement) {
    double sum = 0;
    for (const auto& r : t.rows)
        if (r.intersection == site && r.approach == approach && r.movement == movement) sum += r.count;
    return sum;
}
}  // namespace

TEST(DemoData, CountsAreFlowConsistentAlongTheCorridor) {
    auto t = counts::read_counts(test::source_dir() / "data/demo/counts.csv");
    EXPECT_EQ(t.intersections(), (std::vector<std::string>{"I", "II", "III", "IV"}));
    EXPECT_EQ(t.intervals().size(), 96u);  // a day of 15-minute intervals
    const std::vector<std::string> chain{"I", "II", "III", "IV"};
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        const auto& a = chain[k];
        const auto& b = chain[k + 1];
        // Eastbound: what leaves a towards b (EB through, NB right, SB left) arrives at b's EB
        // approach; there is no junction in between. Over the day only vehicles counted at a
        // before midnight and at b after it may differ: a handful at night.
        double leaving_east = volume(t, a, "EB", 'T') + volume(t, a, "NB", 'R') + volume(t, a, "SB", 'L');
        double arriving_east = volume(t, b, "EB", 'L') + volume(t, b, "EB", 'T') + volume(t, b, "EB", 'R');
        EXPECT_NEAR(leaving_east, arriving_east, 5) << a << " -> " << b;
        EXPECT_GT(arriving_east, 1000);
        double leaving_west = volume(t, b, "WB", 'T') + volume(t, b, "SB", 'R') + volume(t, b, "NB", 'L');
        double arriving_west = volume(t, a, "WB", 'L') + volume(t, a, "WB", 'T') + volume(t, a, "WB", 'R');
        EXPECT_NEAR(leaving_west, arriving_west, 5) << b << " -> " << a;
    }
    // Peak hour entering volumes near the paper's Table 2 (read as veh/h per intersection),
    // within the Poisson draw's spread (5%).
    const std::map<std::string, double> table2{{"I", 1157}, {"II", 1089}, {"III", 928}, {"IV", 789}};
    for (const auto& [site, target] : table2) {
        double peak = 0;
        for (const auto& r : t.rows)
            if (r.intersection == site && r.begin >= 17 * 3600 && r.end <= 18 * 3600) peak += r.count;
        EXPECT_NEAR(peak, target, 0.05 * target) << site;
    }
}

TEST(GeneratedData, PeakHourMatchesTable4) {
    const std::map<std::string, double> table4{{"3-lane", 550}, {"4-lane", 412}, {"7-lane", 235}};
    for (const auto& [name, target] : table4) {
        auto dir = test::source_dir() / "data/generated" / name;
        ASSERT_TRUE(fs::exists(dir / "netgenerate.netgcfg")) << dir;
        auto t = counts::read_counts(dir / "counts.csv");
        double peak = 0;
        for (const auto& r : t.rows)
            if (r.begin >= 17 * 3600 && r.end <= 18 * 3600) peak += r.count;
        // Poisson spread of a few hundred vehicles: within 4 standard deviations.
        EXPECT_NEAR(peak, target, 4 * std::sqrt(target)) << name;
    }
}

TEST(DemoPack, SumoInsertsTheExactRvSharePerRouteInterval) {
    auto dir = test::scratch_dir("demo_pack");
    auto pack = dir / "demo";
    auto src = test::source_dir() / "data/demo";
    // Half an hour of the evening peak keeps the run to seconds.
    sumo::run_tool(std::string(CROSSROADS_BIN_DIR) + "/reconstruct",
                   {"--map", (src / "demo.osm.xml").string(), "--counts", (src / "counts.csv").string(), "--sites",
                    (src / "sites.csv").string(), "-b", "17:00", "-e", "17:30", "--out", pack.string()});
    auto result = mix::run({pack, {0.05, 0.35}, 9, {}, {}});
    auto fitted = demand::read_routes(ScenarioPaths{pack}.routes());
    ASSERT_GT(fitted.vehicles.size(), 500u);
    std::map<std::string, std::pair<std::string, double>> group_of;  // vehicle -> (route, interval)
    // The interval a vehicle was fitted for is the 15-minute count interval it departs in.
    for (const auto& v : fitted.vehicles) group_of[v.id] = {v.route, std::floor(v.depart / 900) * 900};

    for (const auto& rate : result.rates) {
        auto cfg = ScenarioPaths{pack}.rate_dir(rate.percent / 100.0) / ScenarioPaths::config_file();
        auto trips = dir / ("tripinfo-" + std::to_string(rate.percent) + ".xml");
        sumo::run_tool("sumo", {"-c", cfg.string(), "--tripinfo-output", trips.string()});
        pugi::xml_document doc;
        ASSERT_TRUE(doc.load_file(trips.c_str()));
        std::map<std::pair<std::string, double>, std::pair<int, int>> inserted;  // -> (vehicles, RVs)
        long total = 0, rvs = 0;
        for (auto trip : doc.child("tripinfos").children("tripinfo")) {
            auto it = group_of.find(trip.attribute("id").value());
            ASSERT_NE(it, group_of.end()) << trip.attribute("id").value();
            bool rv = std::string(trip.attribute("vType").value()) == "rv";
            ++inserted[it->second].first;
            inserted[it->second].second += rv;
            ++total;
            rvs += rv;
        }
        EXPECT_EQ(total, static_cast<long>(fitted.vehicles.size()));  // every vehicle inserted and arrived
        EXPECT_EQ(rvs, (total * rate.percent + 50) / 100) << rate.percent;
        for (const auto& [group, n] : inserted)
            EXPECT_LT(std::fabs(n.second - rate.percent / 100.0 * n.first), 1.0)
                << group.first << " @" << group.second << " rate " << rate.percent;
    }
}
