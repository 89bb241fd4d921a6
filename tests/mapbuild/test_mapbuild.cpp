#include "mapbuild/mapbuild.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "geom/projection.hpp"
#include "net/network.hpp"
#include "sumo/tools.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using namespace crossroads;
using namespace crossroads::mapbuild;
namespace fs = std::filesystem;

namespace {

fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / name;
}

// The junction of the crossing: the one with four incoming legs.
const net::Junction* centre(const net::Network& net) {
    const net::Junction* best = nullptr;
    for (const auto& j : net.junctions())
        if (!j.is_internal() && (!best || j.incoming_edges.size() > best->incoming_edges.size())) best = &j;
    return best;
}

bool has_edge_named(const net::Network& net, const std::string& name) {
    return std::any_of(net.edges().begin(), net.edges().end(), [&](const net::Edge& e) { return e.name == name; });
}

// Checks the crossing built from either fixture: four two-way legs at the centre, Main Street with
// two lanes per direction at 35 mph, the service road open to cars, no parking aisle, no footway,
// and a georeferenced net whose centre projects back to 35.0 N 85.0 W.
void check_crossing(const net::Network& net) {
    ASSERT_TRUE(net.location().georeferenced()) << net.location().proj_parameter;
    EXPECT_NE(net.location().proj_parameter.find("+zone=16"), std::string::npos);
    const net::Junction* c = centre(net);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->incoming_edges.size(), 4u);
    EXPECT_EQ(c->outgoing_edges.size(), 4u);
    net::Point expected = geom::project_to_network(net, 35.0, -85.0);
    EXPECT_LT(std::hypot(c->position.x - expected.x, c->position.y - expected.y), 5.0);  // metres
    int main_street = 0;
    for (const auto& e : net.edges()) {
        if (e.is_internal()) continue;
        EXPECT_TRUE(e.allows_passenger()) << e.id;
        if (e.name == "Main Street") {
            ++main_street;
            EXPECT_EQ(e.lanes.size(), 2u) << e.id;
            EXPECT_NEAR(e.speed(), 35 * 0.44704, 0.01) << e.id;  // 35 mph in m/s
        }
    }
    EXPECT_EQ(main_street, 4);  // two directions, split at the centre
    EXPECT_TRUE(has_edge_named(net, "Mall Drive"));
    EXPECT_TRUE(has_edge_named(net, "Cross Street"));
    // 4 legs x 2 directions + Mall Drive both ways: the parking aisle and the footway are gone.
    int normal = 0;
    for (const auto& e : net.edges()) normal += e.function == net::EdgeFunction::normal;
    EXPECT_EQ(normal, 10);
}

}  // namespace

TEST(MapBuild, DetectsFormats) {
    EXPECT_EQ(detect_format("a/b.osm.xml"), MapFormat::osm);
    EXPECT_EQ(detect_format("b.OSM"), MapFormat::osm);
    EXPECT_EQ(detect_format("b.net.xml"), MapFormat::sumo_net);
    EXPECT_EQ(detect_format("b.geojson"), MapFormat::vector);
    EXPECT_EQ(detect_format("b.gpkg"), MapFormat::vector);
    EXPECT_EQ(detect_format("b.shp"), MapFormat::vector);
    EXPECT_THROW(detect_format("b.csv"), UsageError);
}

TEST(MapBuild, OsmCrossing) {
    fs::path dir = test::scratch_dir("mapbuild_osm");
    auto result = build_network({fixture("crossing.osm.xml"), {}, 0.5}, dir / "net.net.xml");
    EXPECT_EQ(result.roads, 3);  // Main Street, Cross Street, Mall Drive
    net::Network net = net::Network::load(dir / "net.net.xml");
    check_crossing(net);
    // OSM ids are kept: the signal node is the junction (or inside its cluster) and signalised.
    const net::Junction* c = net.find_junction_by_original_id("1");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c, centre(net));
    EXPECT_EQ(c->type, "traffic_light");
    ASSERT_FALSE(net.tl_logics().empty());
    EXPECT_EQ(net.tl_logics().front().type, "actuated");
    // Nothing but the net is left in the directory.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    auto& args = result.netconvert_args;
    EXPECT_NE(std::find(args.begin(), args.end(), "--junctions.join"), args.end());
}

TEST(MapBuild, GeoJsonCrossing) {
    fs::path dir = test::scratch_dir("mapbuild_geojson");
    auto result = build_network({fixture("crossing.geojson"), {}, 0.5}, dir / "net.net.xml");
    EXPECT_EQ(result.roads, 3);
    net::Network net = net::Network::load(dir / "net.net.xml");
    check_crossing(net);
    // Edge ids follow netconvert's OSM naming: WAYID#k and -WAYID#k.
    EXPECT_NE(net.find_edge("10#0"), nullptr);
    EXPECT_NE(net.find_edge("-10#1"), nullptr);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(MapBuild, GeoPackageAndShapefileInAnotherCrs) {
    // The crossing's centre lines in Web Mercator: read through the layer's CRS, not as lon/lat.
    fs::path dir = test::scratch_dir("mapbuild_gpkg_shp");
    sumo::run_tool("ogr2ogr", {"-f", "GPKG", "-t_srs", "EPSG:3857", (dir / "crossing.gpkg").string(),
                               fixture("crossing.geojson").string()});
    sumo::run_tool("ogr2ogr", {"-f", "ESRI Shapefile", "-t_srs", "EPSG:3857", (dir / "crossing.shp").string(),
                               fixture("crossing.geojson").string()});
    for (const char* name : {"crossing.gpkg", "crossing.shp"}) {
        fs::path out = dir / (std::string(name) + ".net.xml");
        auto result = build_network({dir / name, {}, 0.5}, out);
        EXPECT_EQ(result.roads, 3) << name;
        check_crossing(net::Network::load(out));
    }
}

TEST(MapBuild, UserOptionReplacesDefault) {
    fs::path dir = test::scratch_dir("mapbuild_override");
    auto result =
        build_network({fixture("crossing.osm.xml"), {"--tls.default-type", "static"}, 0.5}, dir / "net.net.xml");
    net::Network net = net::Network::load(dir / "net.net.xml");
    ASSERT_FALSE(net.tl_logics().empty());
    EXPECT_EQ(net.tl_logics().front().type, "static");
    EXPECT_EQ(std::count(result.netconvert_args.begin(), result.netconvert_args.end(), "--tls.default-type"), 1);
}

TEST(MapBuild, NoRoadsIsAnInputError) {
    fs::path dir = test::scratch_dir("mapbuild_noroads");
    try {
        build_network({fixture("noroads.osm.xml"), {}, 0.5}, dir / "net.net.xml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no roads"), std::string::npos) << e.what();
        EXPECT_EQ(e.code(), ExitCode::input);
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(MapBuild, AnOsmExtractWithoutItsNodesIsAnInputError) {
    // Ways cut out without the nodes they reference: netconvert said "No nodes loaded" (exit 4).
    fs::path dir = test::scratch_dir("mapbuild_no_nodes");
    write_file_atomic(dir / "cut.osm.xml",
                      "<osm version=\"0.6\">\n<way id=\"1\"><nd ref=\"10\"/><nd ref=\"11\"/>"
                      "<tag k=\"highway\" v=\"primary\"/></way>\n</osm>\n");
    try {
        build_network({dir / "cut.osm.xml", {}, 0.5}, dir / "out" / "net.net.xml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "cut.osm.xml").string());
        EXPECT_NE(std::string(e.what()).find("none of the map's 1 road ways has two of its nodes in the file"),
                  std::string::npos)
            << e.what();
        EXPECT_EQ(e.code(), ExitCode::input);
    }
}

TEST(MapBuild, CentreLineAttributesAndRepeatedIds) {
    // Two features share an id (they must still become distinct edges); lanes as a real, a one-way
    // street drawn against its direction, and a road without attributes (class "road": one lane,
    // 40 km/h).
    fs::path dir = test::scratch_dir("mapbuild_attributes");
    write_file_atomic(dir / "roads.geojson",
                      R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"id": "7", "highway": "primary", "lanes": 4.0, "maxspeed": "50"},
   "geometry": {"type": "LineString", "coordinates": [[-85.002, 35.0], [-85.0, 35.0]]}},
  {"type": "Feature", "properties": {"id": "7", "highway": "residential", "oneway": "-1"},
   "geometry": {"type": "LineString", "coordinates": [[-85.0, 35.0], [-85.0, 35.0015]]}},
  {"type": "Feature", "properties": {},
   "geometry": {"type": "LineString", "coordinates": [[-85.0, 35.0], [-84.998, 35.0]]}}]}
)");
    auto result = build_network({dir / "roads.geojson", {}, 0.5}, dir / "net.net.xml");
    EXPECT_EQ(result.roads, 3);
    net::Network net = net::Network::load(dir / "net.net.xml");
    const net::Edge* primary = net.find_edge("7#0");
    ASSERT_NE(primary, nullptr);
    EXPECT_EQ(primary->lanes.size(), 2u);
    EXPECT_NEAR(primary->speed(), 50 / 3.6, 0.01);
    ASSERT_NE(net.find_edge("-7#0"), nullptr);
    // oneway=-1: only the reverse direction (north to south) exists.
    EXPECT_EQ(net.find_edge("7_1#0"), nullptr);
    const net::Edge* reverse = net.find_edge("-7_1#0");
    ASSERT_NE(reverse, nullptr);
    EXPECT_NEAR(net.departure_bearing(*reverse), 180.0, 5.0);
    int unnamed = 0;
    for (const auto& e : net.edges()) {
        if (e.function != net::EdgeFunction::normal || e.id.find("7") != std::string::npos) continue;
        ++unnamed;
        EXPECT_EQ(e.lanes.size(), 1u) << e.id;
        EXPECT_NEAR(e.speed(), 40 / 3.6, 0.01) << e.id;
    }
    EXPECT_EQ(unnamed, 2);
}

TEST(MapBuild, OnewayValuesOfOtherSchemasAndGeofabriksFclass) {
    // Esri/TIGER write FT/TF; a Geofabrik shapefile has fclass instead of highway and F/T/B for
    // oneway (F along the line, T against it); municipal layers write Y/N. Read as two-way before,
    // with no word; a value still not understood is now named.
    fs::path dir = test::scratch_dir("mapbuild_oneway_schemas");
    struct Case {
        std::string name;
        std::array<std::string, 3> properties;  // of three roads from (-85, 35): west, east, north
        std::vector<std::string> edges, no_edges;
        std::string warning;  // a warning that must be there; empty: none may say "not understood"
    };
    const std::vector<Case> cases{
        {"esri",
         {R"("id": "a", "highway": "primary", "oneway": "FT")", R"("id": "b", "highway": "primary", "oneway": "TF")",
          R"("id": "c", "highway": "residential", "oneway": "sometimes")"},
         {"a#0", "-b#0", "-c#0"},  // c not understood: the class's default, two-way
         {"-a#0", "b#0"},
         "oneway 'sometimes', which is not understood"},
        {"geofabrik",
         {R"("osm_id": "1", "fclass": "primary", "oneway": "T")",
          R"("osm_id": "2", "fclass": "primary", "oneway": "B")",
          R"("osm_id": "3", "fclass": "footway", "oneway": "B")"},
         {"-1#0", "2#0", "-2#0"},
         {"1#0", "3#0", "-3#0"},  // T: one way against the line; fclass footway: no car road
         ""},
        {"municipal",
         {R"("id": "a", "highway": "primary", "oneway": "Y")", R"("id": "b", "highway": "primary", "oneway": "N")",
          R"("id": "c", "highway": "residential", "oneway": "y")"},
         {"a#0", "b#0", "-b#0", "c#0"},
         {"-a#0", "-c#0"},
         ""},
    };
    const char* lines[] = {"[[-85.002, 35.0], [-85.0, 35.0]]", "[[-85.0, 35.0], [-84.998, 35.0]]",
                           "[[-85.0, 35.0], [-85.0, 35.0015]]"};
    for (const auto& c : cases) {
        std::string text = "{\"type\": \"FeatureCollection\", \"features\": [";
        for (size_t i = 0; i < 3; ++i)
            text += std::string(i ? "," : "") + "\n{\"type\": \"Feature\", \"properties\": {" + c.properties[i] +
                    "}, \"geometry\": {\"type\": \"LineString\", \"coordinates\": " + lines[i] + "}}";
        write_file_atomic(dir / (c.name + ".geojson"), text + "]}\n");
        auto result = build_network({dir / (c.name + ".geojson"), {}, 0.5}, dir / (c.name + ".net.xml"));
        net::Network net = net::Network::load(dir / (c.name + ".net.xml"));
        for (const auto& id : c.edges) EXPECT_NE(net.find_edge(id), nullptr) << c.name << " " << id;
        for (const auto& id : c.no_edges) EXPECT_EQ(net.find_edge(id), nullptr) << c.name << " " << id;
        std::string warnings = join(result.warnings, "\n");
        if (c.warning.empty())
            EXPECT_EQ(warnings.find("not understood"), std::string::npos) << c.name << ": " << warnings;
        else
            EXPECT_NE(warnings.find(c.warning), std::string::npos) << c.name << ": " << warnings;
    }
}

TEST(MapBuild, ARoadGivenTwiceIsReadOnce) {
    // The same line twice (a feature copied) doubled the road; two one-way features on one line in
    // opposite directions are a dual carriageway and stay.
    fs::path dir = test::scratch_dir("mapbuild_repeated");
    const std::string east = R"("geometry": {"type": "LineString", "coordinates": [[-85.002, 35.0], [-85.0, 35.0]]}})";
    const std::string west = R"("geometry": {"type": "LineString", "coordinates": [[-85.0, 35.0], [-85.002, 35.0]]}})";
    const std::string north =
        R"("geometry": {"type": "LineString", "coordinates": [[-85.0, 35.0], [-85.0, 35.0015]]}})";
    write_file_atomic(dir / "roads.geojson",
                      R"({"type": "FeatureCollection", "features": [
{"type": "Feature", "properties": {"id": "a", "highway": "primary"}, )" +
                          east + R"(,
{"type": "Feature", "properties": {"id": "b", "highway": "primary"}, )" +
                          west + R"(,
{"type": "Feature", "properties": {"id": "c", "highway": "secondary", "oneway": "yes"}, )" +
                          north + R"(,
{"type": "Feature", "properties": {"id": "d", "highway": "secondary", "oneway": "-1"}, )" +
                          north + R"(]}
)");
    auto result = build_network({dir / "roads.geojson", {}, 0.5}, dir / "net.net.xml");
    EXPECT_EQ(result.roads, 3);  // b is a, drawn the other way
    std::string warnings = join(result.warnings, "\n");
    EXPECT_NE(warnings.find("1 features repeat a road"), std::string::npos) << warnings;
    net::Network net = net::Network::load(dir / "net.net.xml");
    EXPECT_EQ(net.find_edge("b#0"), nullptr);
    EXPECT_EQ(net.find_edge("-b#0"), nullptr);
    EXPECT_NE(net.find_edge("c#0"), nullptr);
    EXPECT_NE(net.find_edge("-d#0"), nullptr);
}

TEST(MapBuild, ARoadEndingOnAnotherWithoutASharedVertexJoinsIt) {
    // A main road drawn as one straight line and three side streets that end on it without a
    // vertex there, as a GIS that does not node its lines draws them: one exactly on the line, one
    // stopping 1 m short, one running 1 m past. Each must meet the main road at a junction;
    // a street 10 m away stays a dead end.
    fs::path dir = test::scratch_dir("mapbuild_dangling_ends");
    // 1e-5 degrees of latitude is about 1.1 m.
    auto line = [](const std::string& id, const std::string& highway, const std::string& coordinates) {
        return R"({"type": "Feature", "properties": {"id": ")" + id + R"(", "highway": ")" + highway +
               R"("}, "geometry": {"type": "LineString", "coordinates": )" + coordinates + "}}";
    };
    write_file_atomic(dir / "roads.geojson",
                      R"({"type": "FeatureCollection", "features": [)" +
                          line("main", "primary", "[[-85.004, 35.0], [-84.996, 35.0]]") + ",\n" +
                          line("on", "residential", "[[-85.003, 34.9985], [-85.003, 35.0]]") + ",\n" +
                          line("short", "residential", "[[-85.001, 35.0015], [-85.001, 35.00001]]") + ",\n" +
                          line("past", "residential", "[[-84.999, 34.9985], [-84.999, 35.00001]]") + ",\n" +
                          line("apart", "residential", "[[-84.997, 34.9985], [-84.997, 34.99991]]") + "]}\n");
    auto result = build_network({dir / "roads.geojson", {}, 0.5}, dir / "net.net.xml");
    std::string warnings = join(result.warnings, "\n");
    EXPECT_NE(warnings.find("3 road ends met another road within 2.0 m"), std::string::npos) << warnings;
    net::Network net = net::Network::load(dir / "net.net.xml");
    // The main road is cut at each of the three junctions: four pieces each way.
    int main_pieces = 0;
    for (const auto& e : net.edges()) main_pieces += e.id.find("main#") != std::string::npos;
    EXPECT_EQ(main_pieces, 8);
    for (const std::string street : {"on", "short", "past"}) {
        const net::Edge* in = net.find_edge(street + "#0");
        ASSERT_NE(in, nullptr) << street;
        const net::Junction* j = net.find_junction(in->to);
        ASSERT_NE(j, nullptr) << street;
        EXPECT_EQ(j->incoming_edges.size(), 3u) << street << " meets the main road at " << in->to;
        EXPECT_FALSE(net.connections_from(in->id).empty()) << street;
    }
    const net::Edge* apart = net.find_edge("apart#0");
    ASSERT_NE(apart, nullptr);
    EXPECT_EQ(net.find_junction(apart->to)->incoming_edges.size(), 1u);
}

TEST(MapBuild, CentreLinesWithoutRoadsAreAnInputError) {
    fs::path dir = test::scratch_dir("mapbuild_geojson_noroads");
    write_file_atomic(dir / "paths.geojson",
                      R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"highway": "footway"},
   "geometry": {"type": "LineString", "coordinates": [[-85.0, 35.0], [-85.0, 35.001]]}},
  {"type": "Feature", "properties": {"name": "a point"}, "geometry": {"type": "Point", "coordinates": [-85.0, 35.0]}}]}
)");
    try {
        build_network({dir / "paths.geojson", {}, 0.5}, dir / "net.net.xml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "paths.geojson").string());
        EXPECT_NE(e.detail().find("no roads"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "net.net.xml"));
    // Not a map at all.
    write_file_atomic(dir / "junk.geojson", "this is not json");
    EXPECT_THROW(build_network({dir / "junk.geojson", {}, 0.5}, dir / "net.net.xml"), InputError);
}

TEST(MapBuild, NetconvertFailureIsAToolError) {
    fs::path dir = test::scratch_dir("mapbuild_toolerror");
    try {
        build_network({fixture("crossing.osm.xml"), {"--no-such-option"}, 0.5}, dir / "net.net.xml");
        FAIL() << "no error";
    } catch (const ToolError& e) {
        EXPECT_EQ(e.code(), ExitCode::external_tool);
        EXPECT_EQ(e.program(), "netconvert");
        EXPECT_NE(e.status(), 0);
        EXPECT_FALSE(e.last_lines().empty());
    }
    EXPECT_TRUE(fs::is_empty(dir));  // no partial net, no temporary inputs
}

TEST(MapBuild, ExistingNetLosesUnknownVehicleClasses) {
    fs::path dir = test::scratch_dir("mapbuild_vclass");
    std::string text = read_file(test::fixture_net("cross"));
    // Make it look like a SUMO 1.20 net: unknown classes in a disallow and an allow list.
    auto pos = text.find("<lane id=\"N2C_0\"");
    ASSERT_NE(pos, std::string::npos);
    text.insert(pos + 5, " disallow=\"pedestrian subway cable_car\"");
    pos = text.find("<lane id=\"N2C_1\"");
    text.insert(pos + 5, " allow=\"drone\"");
    write_file_atomic(dir / "new.net.xml", text);
    auto result = build_network({dir / "new.net.xml", {}, 0.5}, dir / "out.net.xml");
    ASSERT_EQ(result.warnings.size(), 1u);
    EXPECT_NE(result.warnings[0].find("2 allow/disallow"), std::string::npos) << result.warnings[0];
    std::string out = read_file(dir / "out.net.xml");
    EXPECT_EQ(out.find("subway"), std::string::npos);
    EXPECT_EQ(out.find("drone"), std::string::npos);
    EXPECT_NE(out.find("disallow=\"pedestrian\""), std::string::npos);
    net::Network net = net::Network::load(dir / "out.net.xml");
    EXPECT_FALSE(net.find_lane("N2C_1")->allows_passenger());  // it allowed drones only
    EXPECT_TRUE(net.find_lane("N2C_0")->allows_passenger());
}

TEST(MapBuild, StripCoversLaneChangeListsAndSingleQuotes) {
    // SUMO 1.20+ writes changeLeft/changeRight lists too, and a hand-edited net may quote with '.
    std::string text =
        "<lane allow='passenger scooter' changeLeft=\"scooter bicycle\" changeRight='drone'/>"
        "<edge disallow='subway'/><lane allow=\"bus\"/>";
    EXPECT_EQ(strip_unknown_vclasses(text), 4);
    EXPECT_EQ(text,
              "<lane allow='passenger' changeLeft=\"bicycle\" changeRight='ignoring'/><edge/><lane allow=\"bus\"/>");
}

TEST(MapBuild, StripLeavesKnownClassesAlone) {
    std::string text = "<lane allow=\"passenger bus\"/><lane disallow=\"scooter\"/>";
    EXPECT_EQ(strip_unknown_vclasses(text), 1);
    EXPECT_EQ(text, "<lane allow=\"passenger bus\"/><lane/>");
}
