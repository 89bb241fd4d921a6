// The demand done-when on the real Chattanooga corridor, PM peak 16:00-18:00: the fitted flows
// reach GEH < 5 on every movement-interval except those of the one contradiction the network
// cannot absorb (about 900 more vehicles leave 0414 eastbound than arrive at 0415, 70-87 m
// further, with no junction between), and the route file holds at most 5% more vehicles than
// the minimum the counts imply.
#include "demand/demand.hpp"
#include "reconstruct/reconstruct.hpp"

#include "core/output.hpp"
#include "core/text.hpp"
#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {

// intersection,osm_node from intersections.csv (columns 2 and 7), read here so the test does
// not depend on the sites reader's own parsing of that file.
fs::path sites_file(const fs::path& dir) {
    std::ifstream in(test::chattanooga_dir() / "intersections.csv");
    std::string line;
    std::getline(in, line);
    std::string out = "intersection,osm_node\n";
    while (std::getline(in, line)) {
        std::vector<std::string> f(1);
        bool quoted = false;
        for (char c : line) {
            if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted)
                f.emplace_back();
            else
                f.back() += c;
        }
        if (f.size() > 6) out += f[1] + "," + f[6] + "\n";
    }
    write_file_atomic(dir / "sites.csv", out);
    return dir / "sites.csv";
}

}  // namespace

// One reconstruct of the PM peak from the OSM map, shared by the tests of this file.
struct PmRun {
    fs::path dir;
    reconstruct::Result result;
};
const PmRun& pm_run() {
    static const PmRun run = [] {
        PmRun r;
        r.dir = test::scratch_dir("demand-real-pm");
        reconstruct::ReconstructConfig config;
        config.map = test::chattanooga_dir() / "osm" / "shallowford.osm.xml";
        config.counts = test::chattanooga_dir() / "tmc_15min_long.csv";
        config.sites = sites_file(r.dir);
        config.out = r.dir / "pm";
        config.begin = 16 * 3600;
        config.end = 18 * 3600;
        r.result = reconstruct::run(config);
        return r;
    }();
    return run;
}

TEST(DemandReal, PmPeakFitsEveryMovementButTheKnownContradiction) {
    CROSSROADS_REQUIRE_REAL_DATA();
    const auto& dir = pm_run().dir;
    const auto& f = pm_run().result.demand;

    auto fit = nlohmann::json::parse(read_file(dir / "pm" / "fit.json"));
    EXPECT_EQ(fit["main_road"]["chain"].size(), 6u);
    EXPECT_TRUE(fit["errors"].empty()) << fit["errors"].dump();
    EXPECT_EQ(f.movement_intervals, 576u);  // 72 movements x 8 intervals
    EXPECT_GE(f.geh_share_below_5, 0.97);
    // Every failing movement-interval belongs to the 0414 -> 0415 eastbound contradiction:
    // what 0414 sends east (0414 NB R, 0414 EB T) or what 0415 receives from the west (0415 EB).
    for (const auto& u : fit["unmet"]) {
        std::string where = u["intersection"].get<std::string>() + " " + u["approach"].get<std::string>();
        EXPECT_TRUE(where == "0414 NB" || where == "0414 EB" || where == "0415 EB") << u.dump();
    }
    bool contradiction = false;
    for (const auto& l : fit["links"])
        if (l["from"] == "0414" && l["to"] == "0415") {
            double gap = l["sent"].get<double>() - l["arrived"].get<double>();
            EXPECT_NEAR(gap, 900, 100);
            EXPECT_EQ(l["uncounted_junctions"].get<size_t>(), 0u);
            contradiction = true;
        }
    EXPECT_TRUE(contradiction);

    // No duplication: at most 5% above the minimum the counts imply, far below their sum.
    EXPECT_LE(static_cast<double>(f.vehicles), 1.05 * f.minimum_vehicles);
    EXPECT_GE(static_cast<double>(f.vehicles), 0.85 * f.minimum_vehicles);
    EXPECT_LT(static_cast<double>(f.vehicles), 0.4 * f.sum_counts);

    // The route file holds exactly those vehicles, sorted by departure, inside the period.
    auto routes = demand::read_routes(dir / "pm" / "routes.rou.xml");
    ASSERT_EQ(static_cast<long>(routes.vehicles.size()), f.vehicles);
    for (size_t i = 1; i < routes.vehicles.size(); ++i)
        ASSERT_LE(routes.vehicles[i - 1].depart, routes.vehicles[i].depart);
    EXPECT_GE(routes.vehicles.front().depart, 16 * 3600);
    EXPECT_LT(routes.vehicles.back().depart, 18 * 3600);
    auto manifest = nlohmann::json::parse(read_file(dir / "pm" / "manifest.json"));
    EXPECT_EQ(manifest["options"]["demand"]["router"], "fit");
    EXPECT_EQ(manifest["seed"], 42);
}

namespace {

// Vehicles of a route file as (edges, depart) with edge ids mapped by `rename`.
std::multiset<std::pair<std::string, double>> vehicles(const fs::path& file,
                                                       const std::map<std::string, std::string>& rename) {
    auto routes = demand::read_routes(file);
    std::map<std::string, std::string> edges_of;
    for (const auto& r : routes.routes) {
        std::string edges;
        for (const auto& e : r.edges) edges += (rename.count(e) ? rename.at(e) : e) + " ";
        edges_of[r.id] = edges;
    }
    std::multiset<std::pair<std::string, double>> out;
    for (const auto& v : routes.vehicles) out.insert({edges_of.at(v.route), v.depart});
    return out;
}

}  // namespace

// The corridor comes from the network's topology: the same net with every street name removed
// and every edge id renamed gives the same corridor and the same vehicles on the same roads.
TEST(DemandReal, AnonymisedNetGivesTheSameDemand) {
    CROSSROADS_REQUIRE_REAL_DATA();
    const auto& pm = pm_run();
    auto dir = test::scratch_dir("demand-real-anonymous");
    fs::path original = pm.dir / "pm" / "net.net.xml", anonymous = dir / "anonymous.net.xml";
    sumo::run_tool("python3", {(fs::path(CROSSROADS_SOURCE_DIR) / "bench" / "anonymise_net.py").string(),
                               original.string(), anonymous.string()});
    ASSERT_EQ(read_file(anonymous).find(" name=\""), std::string::npos);
    std::map<std::string, std::string> back;  // renamed -> original
    std::istringstream ids(read_file(anonymous.string() + ".ids.csv"));
    std::string line;
    std::getline(ids, line);
    while (std::getline(ids, line)) {
        auto f = split(line, ',');
        back[f.at(1)] = f.at(0);
    }
    auto run = [&](const fs::path& net, const std::string& name) {
        reconstruct::ReconstructConfig config;
        config.net_file = net;
        config.counts = test::chattanooga_dir() / "tmc_15min_long.csv";
        config.sites = pm.dir / "sites.csv";
        config.out = dir / name;
        config.begin = 16 * 3600;
        config.end = 18 * 3600;
        return reconstruct::run(config).demand;
    };
    auto named = run(original, "named");
    auto anon = run(anonymous, "anonymous");
    auto fit_named = nlohmann::json::parse(read_file(dir / "named" / "fit.json"));
    auto fit_anon = nlohmann::json::parse(read_file(dir / "anonymous" / "fit.json"));
    EXPECT_EQ(fit_anon["main_road"]["chain"], fit_named["main_road"]["chain"]);
    EXPECT_EQ(fit_anon["main_road"]["chain"].size(), 6u);
    EXPECT_TRUE(fit_anon["errors"].empty()) << fit_anon["errors"].dump();
    EXPECT_EQ(anon.vehicles, named.vehicles);
    EXPECT_DOUBLE_EQ(anon.geh_share_below_5, named.geh_share_below_5);
    EXPECT_NEAR(anon.geh_mean, named.geh_mean, 1e-9);
    EXPECT_TRUE(vehicles(dir / "anonymous" / "routes.rou.xml", back) == vehicles(dir / "named" / "routes.rou.xml", {}));
}
