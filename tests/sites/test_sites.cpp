#include "sites/sites.hpp"

#include "core/errors.hpp"
#include "geom/projection.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

using namespace crossroads;
using namespace crossroads::sites;
namespace fs = std::filesystem;

namespace {

// data/fixtures/sites/corridor.net.xml: UTM 16N, network x/y = UTM x/y - (656600, 3877850).
const net::Network& corridor() {
    static net::Network net = net::Network::load(test::source_dir() / "data/fixtures/sites/corridor.net.xml");
    return net;
}

// Reference positions computed with PROJ's own command line, independently of this code:
//   echo "656800 3878000" | cs2cs -f %.8f +proj=utm +zone=16 +datum=WGS84 +to +proj=longlat +datum=WGS84
struct LatLon {
    double lat, lon;
};
const LatLon at_A{35.03252147, -85.28108326};           // UTM 656800,3878000: junction A
const LatLon at_B1{35.03249195, -85.27900122};          // UTM 656990,3878000: junction B1
const LatLon between_B1_B2{35.03249040, -85.27889164};  // UTM 657000,3878000: 10 m from B1 and from B2
const LatLon at_P{35.03245928, -85.27670003};           // UTM 657200,3878000: junction P
const LatLon between_P_Q{35.03245617, -85.27648087};    // UTM 657220,3878000: 20 m from P and from Q
const LatLon at_K{35.03242766, -85.27447554};           // UTM 657403,3878000: the cluster of K1 and K2
const LatLon nowhere{35.03519439, -85.27883493};        // UTM 657000,3878300: 150 m from anything

fs::path write_file(const std::string& name, const std::string& text) {
    static fs::path dir = test::scratch_dir("sites");
    fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
}

counts::Table counts_for(const std::vector<std::string>& sites) {
    counts::Table t;
    t.source = "counts.csv";
    long line = 2;
    for (const auto& s : sites) t.rows.push_back({s, "NB", 'T', 0, 900, 1, line++});
    return t;
}

std::string row(const std::string& id, const LatLon& p) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%s,%.8f,%.8f\n", id.c_str(), p.lat, p.lon);
    return buffer;
}

InputError resolve_error(const SitesFile& sites, const counts::Table& counts, const net::Network& net = corridor()) {
    try {
        resolve(net, sites, counts);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", "none");
}

InputError read_error(const std::string& name, const std::string& text) {
    fs::path p = write_file(name, text);
    try {
        read_sites(p);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), p.string());
        return e;
    }
    ADD_FAILURE() << name << ": no InputError";
    return InputError("", "none");
}

}  // namespace

TEST(Projection, ANetWithoutProjectionCannotTakeLatLon) {
    net::Network cross = net::Network::load(test::fixture_net("cross"));
    ASSERT_FALSE(cross.location().georeferenced());
    EXPECT_THROW(geom::project_to_network(cross, 35.0, -85.0), InputError);
    SitesFile sites = read_sites(write_file("latlon.csv", "intersection,lat,lon\n" + row("X", at_A)));
    InputError e = resolve_error(sites, counts_for({"X"}), cross);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "lat");
    EXPECT_NE(std::string(e.what()).find("has no projection"), std::string::npos) << e.what();
}

TEST(Sites, ReadsEveryForm) {
    SitesFile s = read_sites(write_file("forms.csv",
                                        "site_id,junction_id,osm_node,latitude,longitude,INTID,name\n"
                                        "a,A,,,,4,Main & First\n"
                                        "k,,K2,,,,\n"
                                        "p,,,35.5,-85.25,16,\n"));
    ASSERT_EQ(s.sites.size(), 3u);
    EXPECT_EQ(s.sites[0].junction, "A");
    EXPECT_EQ(s.sites[0].signal_id, "4");
    EXPECT_EQ(s.sites[0].name, "Main & First");
    EXPECT_EQ(s.sites[0].field, "junction_id");
    EXPECT_EQ(s.sites[1].osm_node, "K2");
    EXPECT_EQ(s.sites[1].field, "osm_node");
    ASSERT_TRUE(s.sites[2].lat);
    EXPECT_DOUBLE_EQ(*s.sites[2].lat, 35.5);
    EXPECT_DOUBLE_EQ(*s.sites[2].lon, -85.25);
    EXPECT_EQ(s.sites[2].line, 4);
    EXPECT_EQ(s.sites[2].field, "latitude");
    EXPECT_EQ(s.find("k"), &s.sites[1]);
    EXPECT_EQ(s.find("zz"), nullptr);
}

TEST(Sites, FileErrorsAreLocated) {
    auto e = read_error("nocol.csv", "intersection,x\nA,1\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.field(), "junction");
    e = read_error("misspelt.csv", "intersection,juncton\nA,B1\n");
    EXPECT_EQ(e.field(), "junction");
    EXPECT_NE(std::string(e.what()).find("did you mean 'junction'"), std::string::npos) << e.what();
    e = read_error("signal.csv", "intersection,junction,signal_di\nA,B1,4\n");
    EXPECT_EQ(e.field(), "signal_id");
    EXPECT_EQ(read_sites(write_file("notes.csv", "intersection,junction,notes\nA,B1,x\n")).sites.size(), 1u);
    e = read_error("nosite.csv", "junction\nA\n");
    EXPECT_EQ(e.field(), "intersection");
    e = read_error("halfpos.csv", "intersection,lat\nA,35\n");
    EXPECT_EQ(e.field(), "lon");
    e = read_error("badlat.csv", "intersection,lat,lon\nA,95,-85\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "lat");
    e = read_error("badlon.csv", "intersection,lat,lon\nA,35,west\n");
    EXPECT_EQ(e.field(), "lon");
    e = read_error("twice.csv", "intersection,junction\nA,A\nB,B1\nA,P\n");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("listed twice (also on line 2)"), std::string::npos);
    e = read_error("empty_row.csv", "intersection,junction,osm_node\nA,,\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "junction");
}

TEST(Resolve, ByJunctionIdOsmNodeAndClusterMember) {
    SitesFile s = read_sites(write_file("ids.csv",
                                        "intersection,junction,osm_node,signal_id\n"
                                        "a,A,,4\n"
                                        "k,,K2,\n"
                                        "k1,K1,,\n"));
    // k and k1 both name the cluster: one junction for two sites is an error, so resolve them apart.
    auto r = resolve(corridor(), s, counts_for({"a", "k"}));
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].intersection, "a");
    EXPECT_EQ(r[0].junction, "A");
    EXPECT_EQ(r[0].signal_id, "4");
    EXPECT_TRUE(r[0].extra_junctions.empty());
    EXPECT_EQ(r[1].junction, "cluster_K1_K2");
    auto r1 = resolve(corridor(), s, counts_for({"k1"}));
    EXPECT_EQ(r1[0].junction, "cluster_K1_K2");
    InputError e = resolve_error(s, counts_for({"k", "k1"}));
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("both resolve to junction 'cluster_K1_K2'"), std::string::npos) << e.what();
}

TEST(Resolve, UnknownJunctionOrNode) {
    SitesFile s = read_sites(write_file("unknown.csv", "intersection,junction,osm_node\na,ZZ,\nb,,999\n"));
    InputError e = resolve_error(s, counts_for({"a"}));
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "junction");
    EXPECT_NE(std::string(e.what()).find("junction 'ZZ' is not a junction of the network"), std::string::npos);
    e = resolve_error(s, counts_for({"b"}));
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "osm_node");
}

TEST(Resolve, ByLatLon) {
    SitesFile s = read_sites(write_file(
        "latlon.csv", "intersection,lat,lon\n" + row("a", at_A) + row("p", at_P) + row("k", at_K) + row("b", at_B1)));
    auto r = resolve(corridor(), s, counts_for({"a", "b", "k", "p"}));
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[0].junction, "A");
    EXPECT_EQ(r[1].junction, "B1");
    EXPECT_EQ(r[1].extra_junctions, (std::vector<std::string>{"B2"}));
    EXPECT_EQ(r[2].junction, "cluster_K1_K2");
    EXPECT_EQ(r[3].junction, "P");
    EXPECT_TRUE(r[3].extra_junctions.empty());  // Q is 40 m away: not the same intersection
}

TEST(Resolve, ATieInsideOneDividedIntersectionIsNoAmbiguity) {
    SitesFile s = read_sites(write_file("divided.csv", "intersection,lat,lon\n" + row("b", between_B1_B2)));
    auto r = resolve(corridor(), s, counts_for({"b"}));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].junction, "B1");  // equal incoming edges: the smaller id
    EXPECT_EQ(r[0].extra_junctions, (std::vector<std::string>{"B2"}));
}

TEST(Resolve, NothingWithinTheRadius) {
    SitesFile s = read_sites(write_file("nowhere.csv", "intersection,name,lat,lon\nx,far,35.03519439,-85.27883493\n"));
    InputError e = resolve_error(s, counts_for({"x"}));
    EXPECT_EQ(e.file(), s.source);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "lat");
    EXPECT_NE(std::string(e.what()).find("no junction within 30 m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the nearest is 'B1_N' at 150.3 m"), std::string::npos) << e.what();
    // A wider radius finds it.
    ResolveOptions wide;
    wide.snap_radius = 200;
    EXPECT_EQ(resolve(corridor(), s, counts_for({"x"}), wide)[0].junction, "B1_N");
}

TEST(Resolve, TwoJunctionsEquallyNearIsAmbiguous) {
    SitesFile s = read_sites(write_file("ambiguous.csv", "intersection,lat,lon\n" + row("pq", between_P_Q)));
    InputError e = resolve_error(s, counts_for({"pq"}));
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "lat");
    std::string what = e.what();
    EXPECT_NE(what.find("ambiguous"), std::string::npos) << what;
    EXPECT_NE(what.find("'P' (20 m)"), std::string::npos) << what;
    EXPECT_NE(what.find("'Q' (20 m)"), std::string::npos) << what;
    // A smaller radius leaves neither within reach: still an error, now "no junction within".
    ResolveOptions tight;
    tight.snap_radius = 10;
    EXPECT_THROW(resolve(corridor(), s, counts_for({"pq"}), tight), InputError);
}

TEST(Resolve, WithoutASitesFile) {
    // Ids that are junction ids or cluster members resolve to themselves.
    auto r = resolve(corridor(), SitesFile{}, counts_for({"A", "K2", "P"}));
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[0].junction, "A");
    EXPECT_EQ(r[1].junction, "cluster_K1_K2");
    EXPECT_EQ(r[2].junction, "P");
    // Counts with lat/lon columns are snapped.
    counts::Table with_positions = counts_for({"site-1"});
    with_positions.positions["site-1"] = {at_P.lat, at_P.lon};
    EXPECT_EQ(resolve(corridor(), SitesFile{}, with_positions)[0].junction, "P");
    // Otherwise: pass --sites.
    InputError e = resolve_error(SitesFile{}, counts_for({"0412"}));
    EXPECT_EQ(e.file(), "counts.csv");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "intersection");
    EXPECT_NE(std::string(e.what()).find("pass --sites FILE"), std::string::npos) << e.what();
    // A sites file without the row, for an id the net does not know.
    SitesFile partial = read_sites(write_file("partial.csv", "intersection,junction\na,A\n"));
    e = resolve_error(partial, counts_for({"a", "0412"}));
    EXPECT_EQ(e.file(), partial.source);
    EXPECT_NE(std::string(e.what()).find("no row for the counted intersection '0412'"), std::string::npos);
    SitesFile typo = read_sites(write_file("typo.csv", "intersection,junction\n412,A\n"));
    e = resolve_error(typo, counts_for({"0412"}));
    EXPECT_NE(std::string(e.what()).find("(the file has '412')"), std::string::npos) << e.what();
}

TEST(ExtraJunctions, FollowShortEdgesWithinTheRadius) {
    EXPECT_EQ(extra_junctions(corridor(), "B2", 30), (std::vector<std::string>{"B1"}));
    EXPECT_TRUE(extra_junctions(corridor(), "A", 30).empty());
    EXPECT_TRUE(extra_junctions(corridor(), "P", 30).empty());  // P-Q edge is 25.6 m but Q is 40 m away
    EXPECT_EQ(extra_junctions(corridor(), "P", 45), (std::vector<std::string>{"Q"}));
    EXPECT_TRUE(extra_junctions(corridor(), "B1", 5).empty());  // the 5.6 m edge is not shorter than 5 m
}

// intersections.csv of the real corridor, one vector of fields per row (quoted fields unquoted).
std::vector<std::vector<std::string>> chattanooga_intersections() {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(test::chattanooga_dir() / "intersections.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::vector<std::string> f = test::naive_csv_fields(line);
        rows.push_back(f);
    }
    return rows;
}

// The six GRIDSMART sites by lat/lon only (columns 8, 9 of intersections.csv), resolved on a net,
// must land on the junction of column `expected_column` (or the cluster that holds that node).
// `offset_column`: the expected distance in metres from the lat/lon to the junction (column 10 of
// intersections.csv, measured by the data's authors for chatt.net.xml), or none for the OSM-built net
// whose junctions are the OSM nodes themselves (distance 0). Tolerance 0.1 m: the column has one decimal.
void check_chattanooga_by_latlon(const fs::path& net_path, size_t expected_column, bool offset_column) {
    net::Network net = net::Network::load(net_path);
    ASSERT_TRUE(net.location().georeferenced());
    std::string sites_text = "intersection,lat,lon,signal_id\n";
    std::map<std::string, std::pair<std::string, std::string>> expected;  // id -> junction, INTID
    std::map<std::string, double> offset;
    std::map<std::string, std::pair<double, double>> position;
    for (const auto& f : chattanooga_intersections()) {
        ASSERT_GE(f.size(), 11u);
        expected[f[1]] = {f[expected_column], f[3]};
        offset[f[1]] = offset_column ? std::stod(f[10]) : 0.0;
        position[f[1]] = {std::stod(f[8]), std::stod(f[9])};
        sites_text += f[1] + "," + f[8] + "," + f[9] + "," + f[3] + "\n";
    }
    ASSERT_EQ(expected.size(), 6u);
    SitesFile sites = read_sites(write_file("chatt.csv", sites_text));
    std::vector<std::string> ids;
    for (const auto& [id, j] : expected) ids.push_back(id);
    auto r = resolve(net, sites, counts_for(ids));
    ASSERT_EQ(r.size(), 6u);
    for (const auto& sj : r) {
        const net::Junction* j = net.find_junction(sj.junction);
        ASSERT_NE(j, nullptr);
        const auto& [node, intid] = expected[sj.intersection];
        bool holds = std::find(j->original_ids.begin(), j->original_ids.end(), node) != j->original_ids.end();
        EXPECT_TRUE(holds) << sj.intersection << " snapped to " << sj.junction << ", expected " << node;
        EXPECT_EQ(sj.signal_id, intid);
        auto [lat, lon] = position[sj.intersection];
        net::Point p = geom::project_to_network(net, lat, lon);
        EXPECT_NEAR(std::hypot(p.x - j->position.x, p.y - j->position.y), offset[sj.intersection], 0.1)
            << sj.intersection;
    }
}

// Real-Twin's netconvert build from OSM: junction ids are OSM node ids (column 6). SUMO 1.21
// wrote it; Network::load reads it (only sumo 1.15 itself rejects its vehicle classes).
TEST(Resolve, ChattanoogaSitesByLatLonFindTheirOsmNodes) {
    CROSSROADS_REQUIRE_REAL_DATA();
    check_chattanooga_by_latlon(test::chattanooga_dir() / "sumo" / "chatt_netconvert_from_osm.net.xml", 6, false);
}

// Real-Twin's OpenDRIVE-built net: small integer junction ids (column 4), a plain UTM netOffset.
TEST(Resolve, ChattanoogaSitesByLatLonOnTheRealTwinNet) {
    CROSSROADS_REQUIRE_REAL_DATA();
    check_chattanooga_by_latlon(test::chattanooga_dir() / "sumo" / "chatt.net.xml", 4, true);
}
