// The done-when of the mapping on the real Chattanooga corridor: all six count sites found and
// at least 98% (OSM) / 90% (GeoJSON centre lines) of each site's assigned daily volume mapped,
// through the stages of reconstruct (the whole command runs in the MatchupTable test).
#include "reconstruct/reconstruct.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "csv/reader.hpp"
#include "sumo/tools.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

using namespace crossroads;
using namespace crossroads::reconstruct;
namespace fs = std::filesystem;

namespace {

std::vector<std::map<std::string, std::string>> read_table(const fs::path& path) {
    csv::File file(path);
    std::vector<std::map<std::string, std::string>> rows;
    for (std::vector<std::string> fields; file.next(fields);) {
        std::map<std::string, std::string> row;
        for (size_t i = 0; i < file.header().size() && i < fields.size(); ++i) row[file.header()[i]] = fields[i];
        rows.push_back(std::move(row));
    }
    return rows;
}

// The day's assigned volume per site straight from the raw CSV text, independent of lib/counts.
std::map<std::string, double> assigned_totals() {
    std::map<std::string, double> totals;
    for (const auto& row : read_table(test::chattanooga_dir() / "tmc_15min_long.csv"))
        if (row.at("approach") != "Unassigned") totals[row.at("intersection_id")] += std::stod(row.at("count"));
    return totals;
}

// A sites file built from intersections.csv: by OSM node or by lat/lon only.
fs::path write_sites(const fs::path& dir, bool by_node) {
    std::string text = by_node ? "intersection,osm_node\n" : "intersection,lat,lon\n";
    for (const auto& row : read_table(test::chattanooga_dir() / "intersections.csv")) {
        text += row.at("gridsmart_id") + ",";
        text += by_node ? row.at("osm_node_id") : row.at("lat") + "," + row.at("lon");
        text += "\n";
    }
    fs::path path = dir / (by_node ? "sites_osm.csv" : "sites_latlon.csv");
    write_file_atomic(path, text);
    return path;
}

// The mapping stages of `reconstruct --map MAP --counts tmc_15min_long.csv --sites SITES` on the
// whole day (run() adds the demand stage, which the mapping's done-when does not need).
ReconstructConfig day_config(const fs::path& map, const fs::path& sites) {
    ReconstructConfig config;
    config.map = map;
    config.counts = test::chattanooga_dir() / "tmc_15min_long.csv";
    config.sites = sites;
    config.out = sites.parent_path() / "unused";
    return config;
}

Result map_day(const net::Network& net, const ReconstructConfig& config) {
    Inputs inputs = load_inputs(config);
    Result result;
    result.sites = resolve_sites(net, inputs, config);
    result.movements = movements::map_movements(net, inputs.counts, result.sites);
    return result;
}

// Every site found, its counted volume equal to the raw file's, and at least `min_share` mapped.
void check_shares(const Result& result, double min_share, const std::string& label) {
    auto expected = assigned_totals();
    ASSERT_EQ(expected.size(), 6u);
    ASSERT_EQ(result.movements.summary.size(), 6u);
    for (const auto& s : result.movements.summary) {
        ASSERT_TRUE(expected.count(s.intersection)) << s.intersection;
        EXPECT_FALSE(s.junction.empty()) << s.intersection;
        EXPECT_DOUBLE_EQ(s.counted, expected[s.intersection]) << s.intersection;  // whole vehicles
        EXPECT_GE(s.share(), min_share) << label << " " << s.intersection << " at " << s.junction;
        double unmatched = 0;
        for (const auto& u : result.movements.unmatched)
            if (u.intersection == s.intersection) unmatched += u.total;
        EXPECT_DOUBLE_EQ(s.mapped + unmatched, s.counted) << s.intersection;
        std::cout << "[ share    ] " << label << " " << s.intersection << " junction " << s.junction << ": " << s.mapped
                  << " of " << s.counted << " = " << 100.0 * s.share() << "%\n";
    }
}

}  // namespace

TEST(ReconstructReal, OsmByNodeAndByLatLon) {
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path dir = test::scratch_dir("reconstruct_real_osm");
    fs::path map = test::chattanooga_dir() / "osm" / "shallowford.osm.xml";
    auto by_node_config = day_config(map, write_sites(dir, true));
    prepare_network(by_node_config, dir / "net.net.xml");
    net::Network net = net::Network::load(dir / "net.net.xml");
    Result by_node = map_day(net, by_node_config);
    check_shares(by_node, 0.98, "osm/osm_node");
    // The junction of each site is its OSM node (or the cluster that holds it).
    std::map<std::string, std::string> node_of;
    for (const auto& row : read_table(test::chattanooga_dir() / "intersections.csv"))
        node_of[row.at("gridsmart_id")] = row.at("osm_node_id");
    for (const auto& s : by_node.movements.summary) {
        const net::Junction* j = net.find_junction(s.junction);
        ASSERT_NE(j, nullptr);
        EXPECT_NE(std::find(j->original_ids.begin(), j->original_ids.end(), node_of[s.intersection]),
                  j->original_ids.end())
            << s.intersection;
    }

    Result by_position = map_day(net, day_config(map, write_sites(dir, false)));
    check_shares(by_position, 0.98, "osm/lat-lon");
    // Both ways of naming a site find the same junction and the same movements.
    for (size_t i = 0; i < 6; ++i)
        EXPECT_EQ(by_node.movements.summary[i].junction, by_position.movements.summary[i].junction);
    EXPECT_EQ(movements::to_csv(by_node.movements), movements::to_csv(by_position.movements));
}

TEST(ReconstructReal, GeoJsonCentreLines) {
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path dir = test::scratch_dir("reconstruct_real_geojson");
    fs::path geojson = dir / "shallowford.geojson";
    // GDAL's OSM driver, `lines` layer: one feature per way, lanes/oneway/maxspeed in other_tags.
    sumo::run_tool("ogr2ogr", {"-f", "GeoJSON", geojson.string(),
                               (test::chattanooga_dir() / "osm" / "shallowford.osm.xml").string(), "lines"});
    auto config = day_config(geojson, write_sites(dir, false));
    prepare_network(config, dir / "net.net.xml");
    net::Network net = net::Network::load(dir / "net.net.xml");
    EXPECT_TRUE(net.location().georeferenced());
    check_shares(map_day(net, config), 0.90, "geojson/lat-lon");
}

TEST(ReconstructReal, RealTwinNetAgreesWithItsMatchupTable) {
    // Real-Twin's own net (written by SUMO 1.21: it needs the vClass clean-up to load in 1.15) with
    // the sites named by its junction ids: every movement we map must be the one Real-Twin's
    // hand-checked MatchupTable gives for that GRIDSMART turn (matchup_table.csv).
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path dir = test::scratch_dir("reconstruct_real_matchup");
    std::string sites = "intersection,junction\n";
    for (const auto& row : read_table(test::chattanooga_dir() / "intersections.csv"))
        sites += row.at("gridsmart_id") + "," + row.at("sumo_junction_id_chatt_net") + "\n";
    write_file_atomic(dir / "sites.csv", sites);
    ReconstructConfig config;
    config.net_file = test::chattanooga_dir() / "sumo" / "chatt.net.xml";
    config.counts = test::chattanooga_dir() / "tmc_15min_long.csv";
    config.sites = dir / "sites.csv";
    config.out = dir / "out";
    // The evening peak only: the counts hold every movement in every interval (zeros included),
    // so the movements are the day's, and the later stages have less to do.
    config.begin = 16 * 3600;
    config.end = 18 * 3600;
    Result result = run(config);
    bool stripped = false;
    for (const auto& w : result.warnings) stripped |= w.find("does not know") != std::string::npos;
    EXPECT_TRUE(stripped);
    ASSERT_EQ(result.movements.summary.size(), 6u);
    for (const auto& s : result.movements.summary) EXPECT_GE(s.share(), 0.98) << s.intersection;

    // matchup: "0417) Shallowford Rd & Gunbarrel Rd" + "NBR" -> (-308, -304)
    std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> matchup;
    for (const auto& row : read_table(test::chattanooga_dir() / "matchup_table.csv")) {
        const std::string& name = row.at("IntersectionName_GridSmart");
        if (name.size() < 4 || row.at("Turn_GridSmart").empty()) continue;
        matchup[{name.substr(0, 4), row.at("Turn_GridSmart")}] = {row.at("sumo_from_edge"), row.at("sumo_to_edge")};
    }
    ASSERT_GT(matchup.size(), 60u);
    ASSERT_GT(result.movements.rows.size(), 60u);
    for (const auto& m : result.movements.rows) {
        auto it = matchup.find({m.intersection, m.approach + m.movement});
        ASSERT_NE(it, matchup.end()) << m.intersection << " " << m.approach << m.movement;
        EXPECT_EQ(m.from_edge, it->second.first) << m.intersection << " " << m.approach << m.movement;
        EXPECT_EQ(m.to_edge, it->second.second) << m.intersection << " " << m.approach << m.movement;
    }
}

// Vendor files as they come: `reconstruct --counts gridsmart_raw/` (the six raw GRIDSMART
// workbooks) writes the same counts.csv as `--counts tmc_15min_long.csv`, byte for byte, and
// manifest.json names each workbook with its layout.
TEST(ReconstructReal, GridsmartWorkbooksGiveTheTidyCountsCsv) {
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path dir = test::scratch_dir("reconstruct_real_gridsmart");
    auto pack = [&](const counts::Sources& counts, const std::string& name) {
        ReconstructConfig config;
        config.map = test::chattanooga_dir() / "osm" / "shallowford.osm.xml";
        config.counts = counts;
        config.sites = write_sites(dir, true);
        config.out = dir / name;
        config.begin = 16 * 3600;
        config.end = 18 * 3600;
        run(config);
        return dir / name;
    };
    fs::path raw = pack(test::chattanooga_dir() / "gridsmart_raw", "raw");
    fs::path tidy = pack(test::chattanooga_dir() / "tmc_15min_long.csv", "tidy");
    auto text = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    std::string counts = text(raw / "counts.csv");
    EXPECT_EQ(counts, text(tidy / "counts.csv"));
    EXPECT_EQ(std::count(counts.begin(), counts.end(), '\n'), 1 + 8 * 78);  // header + 8 intervals x 78 movements
    auto manifest = nlohmann::json::parse(text(raw / "manifest.json"));
    EXPECT_EQ(manifest["inputs"]["counts"]["layout"], "gridsmart-xls");
    ASSERT_EQ(manifest["inputs"]["counts"]["files"].size(), 6u);
    EXPECT_EQ(manifest["inputs"]["counts"]["files"][0]["layout"], "gridsmart-xls");
    EXPECT_EQ(nlohmann::json::parse(text(tidy / "manifest.json"))["inputs"]["counts"]["layout"], "long");
}

// chatt_netconvert_from_osm.net.xml was made without a type map: every edge has priority -1, and
// at four junctions between the signals a one-lane side street with the higher speed limit is the
// major road. reconstruct gives the main road (found from topology) the right of way there and
// records it; --keep-map-control keeps the map's.
TEST(ReconstructReal, TheMainRoadGetsTheRightOfWayTheCroppedNetGivesASideStreet) {
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path dir = test::scratch_dir("reconstruct_real_right_of_way");
    std::string sites = "intersection,junction\n";
    for (const auto& row : read_table(test::chattanooga_dir() / "intersections.csv"))
        sites += row.at("gridsmart_id") + "," + row.at("osm_node_id") + "\n";
    write_file_atomic(dir / "sites.csv", sites);
    auto reconstructed = [&](bool keep_map_control) {
        ReconstructConfig config;
        config.net_file = test::chattanooga_dir() / "sumo" / "chatt_netconvert_from_osm.net.xml";
        config.counts = test::chattanooga_dir() / "tmc_15min_long.csv";
        config.sites = dir / "sites.csv";
        config.out = dir / (keep_map_control ? "kept" : "given");
        config.begin = 16 * 3600;
        config.end = 18 * 3600;
        config.keep_map_control = keep_map_control;
        run(config);
        std::ifstream in(config.out / "reconstruct.json");
        return std::make_pair(net::Network::load(config.out / "net.net.xml"), nlohmann::json::parse(in));
    };
    auto [net, log] = reconstructed(false);
    const auto& given = log["main_road_right_of_way"];
    std::set<std::string> junctions;
    for (const auto& entry : given) {
        const std::string junction = entry["junction"];
        junctions.insert(junction);
        EXPECT_EQ(entry["map_type"], "priority") << junction;
        std::set<std::string> main_edges;
        for (const auto& e : entry["main_road_edges"]) {
            main_edges.insert(e["edge"].get<std::string>());
            EXPECT_GT(e["priority_after"].get<int>(), e["priority_before"].get<int>()) << junction;
            EXPECT_EQ(net.find_edge(e["edge"])->priority, e["priority_after"].get<int>()) << junction;
        }
        // in the written net, no main-road link there yields to the side streets any more
        for (const auto& link : net.junction_links(junction)) {
            const auto& c = *link.connection;
            if (!main_edges.count(c.from) || !main_edges.count(c.to) || c.dir == 't') continue;
            for (const auto& other : net.junction_links(junction)) {
                if (main_edges.count(other.connection->from)) continue;
                EXPECT_FALSE(net.find_junction(junction)->yields(link.request, other.request))
                    << junction << ": " << c.from << " -> " << c.to << " yields to " << other.connection->from;
            }
        }
    }
    EXPECT_EQ(junctions, (std::set<std::string>{"202648848", "6715816100", "7043231282", "7564605312"}));
    auto [kept_net, kept_log] = reconstructed(true);
    EXPECT_TRUE(kept_log["main_road_right_of_way"].empty());
    EXPECT_EQ(kept_net.find_edge("202626202202648848")->priority, -1);
}
