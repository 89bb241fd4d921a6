#include "mapbuild/mapbuild.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/quote.hpp"
#include "core/text.hpp"
#include "format/csv.hpp"
#include "geom/projection.hpp"
#include "net/network.hpp"
#include "sumo/tools.hpp"
#include "sumo/xml.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>
#include <pugixml.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace crossroads::mapbuild {
namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Removes the files it names when it goes out of scope (temporary netconvert inputs).
class TemporaryFiles {
public:
    fs::path add(fs::path path) {
        m_paths.push_back(path);
        return path;
    }
    ~TemporaryFiles() {
        std::error_code ec;
        for (const auto& p : m_paths) fs::remove(p, ec);
    }

private:
    std::vector<fs::path> m_paths;
};

fs::path beside(const fs::path& out_net, const std::string& suffix) {
    return out_net.parent_path() / (out_net.filename().string() + suffix);
}

// The command line: defaults, minus any a user option of the same long name replaces, then the
// user's options. netconvert refuses an option given twice, so the user's must replace ours.
std::vector<std::string> merge_options(const std::vector<std::pair<std::string, std::string>>& defaults,
                                       const std::vector<std::string>& user) {
    std::set<std::string> named;
    for (const auto& token : user) {
        if (token.rfind("--", 0) != 0) continue;
        named.insert(token.substr(0, token.find('=')));
    }
    std::vector<std::string> args;
    for (const auto& [name, value] : defaults) {
        if (named.count(name)) continue;
        args.push_back(name);
        if (!value.empty()) args.push_back(value);
    }
    args.insert(args.end(), user.begin(), user.end());
    return args;
}

// OSM highway classes that carry cars. Anything else (footway, cycleway, path, steps, track,
// proposed, construction, ...) is not a road for an intersection study.
const std::set<std::string>& car_highways() {
    static const std::set<std::string> classes{"motorway",      "motorway_link", "trunk",        "trunk_link",
                                               "primary",       "primary_link",  "secondary",    "secondary_link",
                                               "tertiary",      "tertiary_link", "unclassified", "residential",
                                               "living_street", "service",       "road"};
    return classes;
}

// Parking aisles are the lanes between parking bays: opening service roads to cars must not open
// them, or routes would cut through car parks (LESSONS.md, point 7).
bool is_parking_aisle(const std::string& service) {
    return service == "parking_aisle";
}

// Our additions to netconvert's OSM type map. highway=service is closed to cars in SUMO's map,
// but real count sites sit on service roads (Lifestyle Way and Napier Rd in Chattanooga), so
// service roads are opened to road vehicles at 30 km/h (SUMO's own is 20 km/h, for delivery only).
const char* service_type_map = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by crossroads mapbuild: highway=service opened to cars (see mapbuild.cpp). -->
<types>
    <type id="highway.service" numLanes="1" speed="8.33" priority="1" oneway="false"
          allow="passenger taxi bus coach delivery truck trailer motorcycle moped emergency evehicle bicycle pedestrian"/>
</types>
)";

// ---- OSM ------------------------------------------------------------------------------------

struct OsmPrepared {
    fs::path input;  // the file netconvert reads (the map itself, or a filtered copy)
    int roads = 0;
    int dropped_aisles = 0;
};

OsmPrepared prepare_osm(const fs::path& map, const fs::path& filtered, TemporaryFiles& temporaries) {
    pugi::xml_document doc;
    pugi::xml_parse_result parsed = doc.load_file(map.c_str());
    if (!parsed) {
        throw InputError(map.string(), 0, "",
                         std::string("not a readable OSM XML file: ") + parsed.description() + " at byte " +
                             std::to_string(parsed.offset));
    }
    pugi::xml_node root = doc.child("osm");
    if (!root) throw InputError(map.string(), 1, "", "not an OSM XML file: the root element is not <osm>");
    OsmPrepared out;
    out.input = map;
    std::vector<pugi::xml_node> aisles;
    std::unordered_set<std::string> nodes;
    for (pugi::xml_node node : root.children("node")) nodes.insert(node.attribute("id").as_string());
    int drawable = 0;  // road ways with at least two of their nodes in the file
    for (pugi::xml_node way : root.children("way")) {
        std::string highway, service;
        for (pugi::xml_node tag : way.children("tag")) {
            std::string k = tag.attribute("k").as_string();
            if (k == "highway") highway = tag.attribute("v").as_string();
            if (k == "service") service = tag.attribute("v").as_string();
        }
        if (!car_highways().count(highway)) continue;
        if (highway == "service" && is_parking_aisle(service)) {
            aisles.push_back(way);
            continue;
        }
        ++out.roads;
        int held = 0;
        for (pugi::xml_node nd : way.children("nd")) held += nodes.count(nd.attribute("ref").as_string()) > 0;
        drawable += held >= 2;
    }
    if (out.roads == 0) {
        throw InputError(map.string(), 0, "highway",
                         "the map has no roads: no way is tagged highway=motorway, trunk, primary, secondary, "
                         "tertiary, unclassified, residential, living_street, service or road (or their _link)");
    }
    if (drawable == 0)
        throw InputError(map.string(), 0, "nd",
                         "none of the map's " + std::to_string(out.roads) +
                             " road ways has two of its nodes in the file: an extract cut without its nodes? "
                             "Export the ways with their nodes (e.g. osmium extract --strategy complete_ways, or "
                             "Overpass with '>; out skel')");
    out.dropped_aisles = static_cast<int>(aisles.size());
    if (!aisles.empty()) {
        for (auto& way : aisles) root.remove_child(way);
        if (!doc.save_file(temporaries.add(filtered).c_str())) throw Error("cannot write " + filtered.string());
        out.input = filtered;
    }
    return out;
}

// ---- centre lines (GDAL) --------------------------------------------------------------------

// Defaults per highway class for centre-line imports; the attributes of a feature override them.
struct RoadClass {
    int lanes;     // per direction
    double kmh;    // speed limit
    int priority;  // netconvert right of way: the higher road keeps it
    bool oneway;   // OSM's implied one-way
};

const std::map<std::string, RoadClass>& road_classes() {
    static const std::map<std::string, RoadClass> classes{
        {"motorway", {2, 100, 13, true}},     {"motorway_link", {1, 60, 12, true}},
        {"trunk", {2, 80, 11, false}},        {"trunk_link", {1, 50, 10, false}},
        {"primary", {2, 60, 10, false}},      {"primary_link", {1, 50, 9, false}},
        {"secondary", {1, 50, 9, false}},     {"secondary_link", {1, 40, 8, false}},
        {"tertiary", {1, 50, 8, false}},      {"tertiary_link", {1, 40, 7, false}},
        {"unclassified", {1, 40, 5, false}},  {"residential", {1, 40, 4, false}},
        {"living_street", {1, 20, 3, false}}, {"service", {1, 30, 2, false}},
        {"road", {1, 40, 3, false}}};
    return classes;
}

// The `other_tags` column of GDAL's OSM driver: "k"=>"v","k2"=>"v2" (an hstore string). Lanes,
// maxspeed and oneway land there in an `ogr2ogr ... lines` export.
std::map<std::string, std::string> parse_hstore(const std::string& text) {
    std::map<std::string, std::string> out;
    size_t i = 0;
    auto quoted = [&](std::string& into) {
        if (i >= text.size() || text[i] != '"') return false;
        ++i;
        while (i < text.size() && text[i] != '"') {
            if (text[i] == '\\' && i + 1 < text.size()) ++i;
            into += text[i++];
        }
        if (i >= text.size()) return false;
        ++i;
        return true;
    };
    while (i < text.size()) {
        std::string key, value;
        if (!quoted(key)) break;
        if (text.compare(i, 2, "=>") != 0) break;
        i += 2;
        if (!quoted(value)) break;
        out[key] = value;
        while (i < text.size() && (text[i] == ',' || text[i] == ' ')) ++i;
    }
    return out;
}

// "50" (km/h), "35 mph", "50 km/h"; nothing for "none", "signals", "walk" ...
std::optional<double> parse_maxspeed_kmh(const std::string& text) {
    std::string t = to_lower(trim(text));
    double factor = 1.0;
    for (const char* unit : {"mph"}) {
        if (ends_with(t, unit)) {
            factor = 1.609344;
            t = trim(t.substr(0, t.size() - std::string(unit).size()));
        }
    }
    for (const char* unit : {"km/h", "kmh", "kph"}) {
        if (ends_with(t, unit)) t = trim(t.substr(0, t.size() - std::string(unit).size()));
    }
    auto value = parse_double(t);
    if (!value || *value <= 0) return std::nullopt;
    return *value * factor;
}

struct Road {
    std::string id;
    std::string highway;
    std::string name;
    int lanes_forward = 1;
    int lanes_backward = 1;
    double speed = net::kDefaultSpeed;  // m/s
    int priority = 1;
    int direction = 0;  // 0 both, 1 forward only, -1 backward only
    std::vector<std::pair<double, double>> lonlat;
    std::vector<size_t> vertices;  // after snapping
};

struct VectorRoads {
    std::vector<Road> roads;
    std::vector<std::string> warnings;
    std::set<std::string> travelled;  // travel_key of every road kept
    int repeated = 0;                 // roads left out: another one already drives the same line
};

// Where a road can be driven, as text: each direction it allows as its points in driving order
// (to 1e-7 degrees, about 1 cm), sorted. Two features with one key are the same road twice (a
// layer exported twice, a feature copied), which would double its lanes; two one-way features
// on one line in opposite directions (a dual carriageway drawn on its centre line) differ.
std::string travel_key(const Road& road) {
    auto points = [&](bool reversed) {
        std::string s;
        for (size_t k = 0; k < road.lonlat.size(); ++k) {
            const auto& [x, y] = road.lonlat[reversed ? road.lonlat.size() - 1 - k : k];
            s += format_fixed(x, 7) + "," + format_fixed(y, 7) + " ";
        }
        return s;
    };
    std::vector<std::string> ways;
    if (road.direction >= 0) ways.push_back(points(false));
    if (road.direction <= 0) ways.push_back(points(true));
    std::sort(ways.begin(), ways.end());
    return join(ways, "|");
}

std::string field_text(OGRFeature& feature, const char* name) {
    int index = feature.GetFieldIndex(name);
    if (index < 0 || !feature.IsFieldSetAndNotNull(index)) return {};
    return trim(feature.GetFieldAsString(index));
}

// The transformation of a layer's coordinates to WGS 84 (null: already WGS 84, or no
// coordinate system, which is read as WGS 84 with a warning).
std::unique_ptr<OGRCoordinateTransformation> to_wgs84_of(OGRLayer& layer, const OGRSpatialReference& wgs84,
                                                         const fs::path& map, VectorRoads& out) {
    std::unique_ptr<OGRCoordinateTransformation> to_wgs84;
    if (const OGRSpatialReference* srs = layer.GetSpatialRef()) {
        std::unique_ptr<OGRSpatialReference> source(srs->Clone());
        source->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        if (!source->IsSame(&wgs84)) {
            to_wgs84.reset(OGRCreateCoordinateTransformation(source.get(), &wgs84));
            if (!to_wgs84)
                throw InputError(map.string(), std::string("layer ") + layer.GetName() +
                                                   ": its coordinate system cannot be converted to WGS 84");
        }
    } else {
        out.warnings.push_back(std::string("layer ") + layer.GetName() +
                               " has no coordinate system; read as WGS 84 longitude/latitude");
    }
    return to_wgs84;
}

// The centre lines of a feature: its line string or the parts of a multi-line; nothing for
// points and polygons.
std::vector<const OGRLineString*> centre_lines(const OGRGeometry& geometry) {
    std::vector<const OGRLineString*> lines;
    auto type = wkbFlatten(geometry.getGeometryType());
    if (type == wkbLineString)
        lines.push_back(geometry.toLineString());
    else if (type == wkbMultiLineString)
        for (const OGRLineString* part : *geometry.toMultiLineString()) lines.push_back(part);
    return lines;
}

// What one feature says of its road, read from its fields or its OSM other_tags.
struct FeatureRoad {
    std::string highway, name;
    const RoadClass* cls = nullptr;
    int total_lanes = 0;
    std::optional<long long> forward_lanes, backward_lanes;
    int direction = 0;
    std::string unknown_oneway;  // a oneway value read as nothing (the class's default), as written
    double kmh = 0;
};

// The direction a oneway value gives (1 along the line, -1 against it, 0 both), or nothing.
// OSM's values, Esri's and TIGER's FT/TF/N, and Geofabrik's shapefiles (`geofabrik`: a layer with
// an fclass field), where F is one way along the line, T against it, B both.
std::optional<int> oneway_direction(const std::string& value, bool geofabrik) {
    const std::string v = to_lower(trim(value));
    if (v == "yes" || v == "y" || v == "true" || v == "1" || v == "ft") return 1;
    if (v == "-1" || v == "reverse" || v == "tf") return -1;
    if (v == "no" || v == "false" || v == "0" || v == "n" || v == "b") return 0;
    if (geofabrik && v == "f") return 1;
    if (geofabrik && v == "t") return -1;
    return std::nullopt;
}

FeatureRoad feature_road(const std::string& highway, const RoadClass& cls,
                         const std::function<std::string(const char*)>& attribute, bool geofabrik) {
    FeatureRoad f;
    f.highway = highway;
    f.cls = &cls;
    f.name = attribute("name");
    // Lane counts may be stored as reals ("4.0") in GeoPackage or Shapefile fields.
    auto lanes_of = [&](const char* name) -> std::optional<long long> {
        auto v = parse_double(attribute(name));
        if (!v || *v < 1) return std::nullopt;
        return std::llround(*v);
    };
    f.total_lanes = static_cast<int>(lanes_of("lanes").value_or(0));
    f.forward_lanes = lanes_of("lanes:forward");
    f.backward_lanes = lanes_of("lanes:backward");
    const std::string oneway = attribute("oneway");
    f.direction = cls.oneway ? 1 : 0;
    if (auto direction = oneway_direction(oneway, geofabrik))
        f.direction = *direction;
    else if (!trim(oneway).empty())
        f.unknown_oneway = oneway;
    if (attribute("junction") == "roundabout" && oneway.empty()) f.direction = 1;
    f.kmh = parse_maxspeed_kmh(attribute("maxspeed")).value_or(cls.kmh);
    return f;
}

// One road per centre line of the feature (ids base, or base_0, base_1, ... for several).
void add_roads(const FeatureRoad& f, const std::string& base, const std::vector<const OGRLineString*>& lines,
               OGRCoordinateTransformation* to_wgs84, const fs::path& map, VectorRoads& out) {
    const RoadClass& cls = *f.cls;
    for (size_t part = 0; part < lines.size(); ++part) {
        Road road;
        road.id = lines.size() > 1 ? base + "_" + std::to_string(part) : base;
        road.highway = f.highway;
        road.name = f.name;
        road.priority = cls.priority;
        road.speed = f.kmh / 3.6;
        road.direction = f.direction;
        // lanes: the total for the road; two-way roads split it (forward gets the odd one).
        if (f.direction == 0) {
            int fw = f.total_lanes > 0 ? (f.total_lanes + 1) / 2 : cls.lanes;
            int bw = f.total_lanes > 0 ? std::max(1, f.total_lanes / 2) : cls.lanes;
            road.lanes_forward = static_cast<int>(f.forward_lanes.value_or(fw));
            road.lanes_backward = static_cast<int>(f.backward_lanes.value_or(bw));
        } else {
            int n = f.total_lanes > 0 ? f.total_lanes : cls.lanes;
            road.lanes_forward = road.lanes_backward = n;
        }
        road.lanes_forward = std::max(1, road.lanes_forward);
        road.lanes_backward = std::max(1, road.lanes_backward);
        const OGRLineString* line = lines[part];
        for (int i = 0; i < line->getNumPoints(); ++i) {
            double x = line->getX(i), y = line->getY(i);
            if (to_wgs84 && !to_wgs84->Transform(1, &x, &y))
                throw InputError(map.string(), "feature " + base + ": a point cannot be converted to WGS 84");
            road.lonlat.emplace_back(x, y);
        }
        if (road.lonlat.size() < 2) continue;
        if (!out.travelled.insert(travel_key(road)).second) {
            ++out.repeated;
            continue;
        }
        out.roads.push_back(std::move(road));
    }
}

// The feature's id (osm_id, id, or layer_FID), made unique: a feature id used twice (two
// layers, or a split way) must not give two edges one id.
std::string unique_feature_id(std::string base, std::set<std::string>& used_ids) {
    if (!used_ids.insert(base).second) {
        int n = 1;
        while (!used_ids.insert(base + "_" + std::to_string(n)).second) ++n;
        base += "_" + std::to_string(n);
    }
    return base;
}

// What read_vector_roads read past, for its warnings.
struct SkippedFeatures {
    int not_car_roads = 0, parking_aisles = 0, unclassed = 0;
    std::map<std::string, int> unknown_oneway;  // value as written -> features
};

// The road class of a feature: OSM's highway, else Geofabrik's fclass; "road" (and counted as
// unclassed) when it has neither.
std::string highway_of(const std::function<std::string(const char*)>& attribute, SkippedFeatures& skipped) {
    std::string highway = to_lower(attribute("highway"));
    if (highway.empty()) highway = to_lower(attribute("fclass"));
    if (highway.empty()) {
        ++skipped.unclassed;
        highway = "road";
    }
    return highway;
}

void skipped_warnings(const SkippedFeatures& skipped, std::vector<std::string>& warnings) {
    if (skipped.not_car_roads)
        warnings.push_back(std::to_string(skipped.not_car_roads) +
                           " features that are not car roads (footway, cycleway, ...) were left out");
    if (skipped.parking_aisles)
        warnings.push_back(std::to_string(skipped.parking_aisles) +
                           " parking aisles (service=parking_aisle) were left out");
    if (skipped.unclassed)
        warnings.push_back(std::to_string(skipped.unclassed) +
                           " features have no highway (or fclass) attribute and are read as roads of class 'road' "
                           "(its default lanes and speed, unless lanes and maxspeed say otherwise)");
    for (const auto& [value, n] : skipped.unknown_oneway)
        warnings.push_back(std::to_string(n) + " features have oneway " + quoted_value(value) +
                           ", which is not understood (yes/no/-1, Y/N, true/false, 1/0, FT/TF/B): read as their road "
                           "class's default");
}

VectorRoads read_vector_roads(const fs::path& map) {
    GDALAllRegister();
    std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(
        GDALOpenEx(map.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
    if (!ds) {
        throw InputError(map.string(), std::string("cannot open as a vector map (GeoJSON, GeoPackage, Shapefile): ") +
                                           CPLGetLastErrorMsg());
    }
    VectorRoads out;
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    // x = longitude, y = latitude whatever the CRS's official axis order (GDAL 3 honours EPSG's
    // lat/lon order otherwise, and the roads would land in the wrong place).
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    SkippedFeatures skipped;
    std::set<std::string> used_ids;
    for (OGRLayer* layer : ds->GetLayers()) {
        auto to_wgs84 = to_wgs84_of(*layer, wgs84, map, out);
        const bool geofabrik = layer->GetLayerDefn()->GetFieldIndex("fclass") >= 0;  // its F/T oneway values
        layer->ResetReading();
        OGRFeature* raw = nullptr;
        while ((raw = layer->GetNextFeature()) != nullptr) {
            std::unique_ptr<OGRFeature> feature(raw);
            OGRGeometry* geometry = feature->GetGeometryRef();
            if (!geometry) continue;
            std::vector<const OGRLineString*> lines = centre_lines(*geometry);
            if (lines.empty() && wkbFlatten(geometry->getGeometryType()) != wkbMultiLineString) continue;
            auto tags = parse_hstore(field_text(*feature, "other_tags"));
            std::function<std::string(const char*)> attribute = [&](const char* name) {
                std::string v = field_text(*feature, name);
                if (v.empty()) {
                    auto it = tags.find(name);
                    if (it != tags.end()) v = it->second;
                }
                return v;
            };
            std::string highway = highway_of(attribute, skipped);
            auto cls = road_classes().find(highway);
            if (cls == road_classes().end()) {
                ++skipped.not_car_roads;
                continue;
            }
            if (highway == "service" && is_parking_aisle(attribute("service"))) {
                ++skipped.parking_aisles;
                continue;
            }
            std::string base = attribute("osm_id");
            if (base.empty()) base = attribute("id");
            if (base.empty()) base = std::string(layer->GetName()) + "_" + std::to_string(feature->GetFID());
            base = unique_feature_id(base, used_ids);
            FeatureRoad road = feature_road(highway, cls->second, attribute, geofabrik);
            if (!road.unknown_oneway.empty()) ++skipped.unknown_oneway[road.unknown_oneway];
            add_roads(road, base, lines, to_wgs84.get(), map, out);
        }
    }
    skipped_warnings(skipped, out.warnings);
    if (out.repeated)
        out.warnings.push_back(std::to_string(out.repeated) +
                               " features repeat a road another feature already gives (the same line, driven the "
                               "same way): left out, or their road would have twice its lanes");
    if (out.roads.empty()) {
        throw InputError(
            map.string(), 0, "highway",
            "the map has no roads: no line feature with a car highway class (or without a highway attribute)");
    }
    return out;
}

// Vertices merged within a tolerance, found through a grid of that cell size.
class VertexIndex {
public:
    explicit VertexIndex(double tolerance) : m_tolerance(tolerance) {}
    size_t add(double x, double y) {
        long cx = cell(x), cy = cell(y);
        for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy) {
                auto it = m_grid.find(key(cx + dx, cy + dy));
                if (it == m_grid.end()) continue;
                for (size_t v : it->second)
                    if (std::hypot(m_points[v].first - x, m_points[v].second - y) <= m_tolerance) return v;
            }
        m_points.emplace_back(x, y);
        m_grid[key(cx, cy)].push_back(m_points.size() - 1);
        return m_points.size() - 1;
    }
    const std::pair<double, double>& point(size_t v) const { return m_points[v]; }
    size_t size() const { return m_points.size(); }

private:
    long cell(double v) const { return static_cast<long>(std::floor(v / m_tolerance)); }
    static long long key(long cx, long cy) { return (static_cast<long long>(cx) << 32) ^ (cy & 0xffffffffLL); }
    double m_tolerance;
    std::vector<std::pair<double, double>> m_points;
    std::unordered_map<long long, std::vector<size_t>> m_grid;
};

std::string fixed2(double v) {
    return format_fixed(v, 2);
}

// The roads' vertices in UTM metres, merged within `tolerance` (Road::vertices); returns, per
// vertex, the roads that pass through it.
std::vector<std::set<size_t>> snap_vertices(VectorRoads& input, const geom::Projector& projector, VertexIndex& index) {
    std::vector<std::set<size_t>> users;
    for (size_t r = 0; r < input.roads.size(); ++r) {
        auto& road = input.roads[r];
        for (const auto& [lon, lat] : road.lonlat) {
            net::Point p = projector.to_network(lat, lon);
            size_t v = index.add(p.x, p.y);
            if (!road.vertices.empty() && road.vertices.back() == v) continue;  // merged into the last
            road.vertices.push_back(v);
        }
        if (users.size() < index.size()) users.resize(index.size());
        for (size_t v : road.vertices) users[v].insert(r);
    }
    return users;
}

// Segments of the roads' lines, found by position through a grid (a segment is listed in every
// cell its box, grown by the reach, touches).
class SegmentIndex {
public:
    struct Segment {
        size_t road;
        size_t first;  // the segment runs from vertices[first] to vertices[first + 1]
    };
    SegmentIndex(const VectorRoads& input, const VertexIndex& vertices, double reach) {
        for (size_t r = 0; r < input.roads.size(); ++r) {
            const auto& vs = input.roads[r].vertices;
            for (size_t i = 0; i + 1 < vs.size(); ++i) {
                const auto& [ax, ay] = vertices.point(vs[i]);
                const auto& [bx, by] = vertices.point(vs[i + 1]);
                for (long cx = cell(std::min(ax, bx) - reach); cx <= cell(std::max(ax, bx) + reach); ++cx)
                    for (long cy = cell(std::min(ay, by) - reach); cy <= cell(std::max(ay, by) + reach); ++cy)
                        m_grid[key(cx, cy)].push_back({r, i});
            }
        }
    }
    const std::vector<Segment>& near(double x, double y) const {
        static const std::vector<Segment> none;
        auto it = m_grid.find(key(cell(x), cell(y)));
        return it == m_grid.end() ? none : it->second;
    }

private:
    static constexpr double cell_size = 25.0;  // metres
    static long cell(double v) { return static_cast<long>(std::floor(v / cell_size)); }
    static long long key(long cx, long cy) { return (static_cast<long long>(cx) << 32) ^ (cy & 0xffffffffLL); }
    std::unordered_map<long long, std::vector<Segment>> m_grid;
};

// Where a dangling road end meets another road: at one of its vertices, or inside a segment.
struct EndJoin {
    size_t road;                      // the road the end joins
    size_t first;                     // its segment
    double along;                     // 0..1 along the segment, for the order of joins on one segment
    std::optional<size_t> at_vertex;  // the other road's vertex the end moves to, if one is in reach
};

// The nearest point of another road's line within `reach` of vertex v (an end of road `own`).
std::optional<EndJoin> nearest_join(const VectorRoads& input, const VertexIndex& vertices, const SegmentIndex& segments,
                                    size_t own, size_t v, double reach) {
    const auto& [px, py] = vertices.point(v);
    std::optional<EndJoin> best;
    double best_distance = reach;
    for (const auto& segment : segments.near(px, py)) {
        if (segment.road == own) continue;
        const auto& vs = input.roads[segment.road].vertices;
        const auto& [ax, ay] = vertices.point(vs[segment.first]);
        const auto& [bx, by] = vertices.point(vs[segment.first + 1]);
        double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
        double t = length2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0) : 0.0;
        double distance = std::hypot(ax + t * dx - px, ay + t * dy - py);
        if (distance > best_distance) continue;
        best_distance = distance;
        EndJoin join{segment.road, segment.first, t, std::nullopt};
        if (std::hypot(ax - px, ay - py) <= reach) join.at_vertex = vs[segment.first];
        if (std::hypot(bx - px, by - py) <= reach && (!join.at_vertex || t > 0.5))
            join.at_vertex = vs[segment.first + 1];
        best = join;
    }
    return best;
}

// A road that ends on another road's line without a shared vertex (a T-junction drawn in a GIS
// that does not node its lines, or an end that stops short of the line or runs past it by a
// little) would stay a dead end beside the road it meets. An end that no other road uses and that
// lies within `reach` of another road joins it there: at that road's vertex when one is within
// reach, else at the end's own point, added to the road's line. Returns how many ends joined.
int join_dangling_ends(VectorRoads& input, const VertexIndex& vertices, std::vector<std::set<size_t>>& users,
                       double reach) {
    SegmentIndex segments(input, vertices, reach);
    // An end that moves to a vertex moves at once (so two ends in reach of each other meet once,
    // at the first's target); one inside a segment is added to that road after the search, in
    // order along each segment, so the segment indices hold meanwhile.
    std::map<std::pair<size_t, size_t>, std::vector<std::pair<double, size_t>>> inserted;
    int joined = 0;
    for (size_t r = 0; r < input.roads.size(); ++r) {
        auto& vs = input.roads[r].vertices;
        if (vs.size() < 2 || vs.front() == vs.back()) continue;
        for (size_t* end : {&vs.front(), &vs.back()}) {
            if (users[*end].size() > 1) continue;
            auto join = nearest_join(input, vertices, segments, r, *end, reach);
            if (!join) continue;
            ++joined;
            if (join->at_vertex) {
                users[*end].erase(r);
                *end = *join->at_vertex;
                users[*end].insert(r);
            } else {
                inserted[{join->road, join->first}].emplace_back(join->along, *end);
                users[*end].insert(join->road);
            }
        }
    }
    for (auto it = inserted.rbegin(); it != inserted.rend(); ++it) {  // from the line's end: indices hold
        auto& [key, points] = *it;
        std::sort(points.begin(), points.end());
        auto& vs = input.roads[key.first].vertices;
        auto at = vs.begin() + static_cast<long>(key.second) + 1;
        for (const auto& point : points) at = vs.insert(at, point.second) + 1;
    }
    return joined;
}

// A vertex is a node where lines end or where two lines share it (they meet there); lines
// that cross without a shared vertex are bridges and stay apart.
std::vector<bool> node_vertices(const VectorRoads& input, const std::vector<std::set<size_t>>& users, size_t vertices) {
    std::vector<bool> is_node(vertices, false);
    for (const auto& road : input.roads) {
        if (road.vertices.size() < 2) continue;
        is_node[road.vertices.front()] = is_node[road.vertices.back()] = true;
        std::map<size_t, int> seen;
        for (size_t v : road.vertices) {
            if (users[v].size() > 1) is_node[v] = true;
            if (++seen[v] > 1) is_node[v] = true;  // the line touches itself
        }
        // A closed line would be one edge from a node to itself: split it in the middle.
        if (road.vertices.front() == road.vertices.back() && road.vertices.size() >= 3)
            is_node[road.vertices[road.vertices.size() / 2]] = true;
    }
    return is_node;
}

// The plain edges: each road cut at its nodes, both directions of a two-way road; `used_nodes`
// gets the nodes they join.
std::string plain_edges_xml(const VectorRoads& input, const VertexIndex& index, const std::vector<bool>& is_node,
                            std::set<size_t>& used_nodes) {
    sumo::XmlWriter edges("edges", "Written by crossroads mapbuild from road centre lines.");
    auto shape_of = [&](const std::vector<size_t>& vs) {
        std::string s;
        for (size_t v : vs)
            s += (s.empty() ? "" : " ") + fixed2(index.point(v).first) + "," + fixed2(index.point(v).second);
        return s;
    };
    auto edge_line = [&](const std::string& id, const Road& road, const std::vector<size_t>& vs, int lanes) {
        pugi::xml_node edge = edges.add("edge", {{"id", id},
                                                 {"from", "n" + std::to_string(vs.front())},
                                                 {"to", "n" + std::to_string(vs.back())},
                                                 {"priority", std::to_string(road.priority)},
                                                 {"numLanes", std::to_string(lanes)},
                                                 {"speed", format::csv_number(road.speed, 2)}});
        if (!road.name.empty()) sumo::append_attributes(edge, {{"name", road.name}});
        sumo::append_attributes(edge, {{"shape", shape_of(vs)}});
    };
    for (const auto& road : input.roads) {
        std::vector<size_t> piece{road.vertices.empty() ? 0 : road.vertices.front()};
        int k = 0;
        for (size_t i = 1; i < road.vertices.size(); ++i) {
            piece.push_back(road.vertices[i]);
            if (!is_node[road.vertices[i]]) continue;
            if (piece.front() != piece.back()) {
                std::string id = road.id + "#" + std::to_string(k++);
                if (road.direction >= 0) edge_line(id, road, piece, road.lanes_forward);
                if (road.direction <= 0) {
                    std::vector<size_t> reversed(piece.rbegin(), piece.rend());
                    edge_line("-" + id, road, reversed, road.lanes_backward);
                }
                used_nodes.insert(piece.front());
                used_nodes.insert(piece.back());
            }
            piece = {road.vertices[i]};
        }
    }
    return edges.text();
}

// The plain nodes with the <location>: the UTM boundary of the nodes, the original one in
// degrees, the projection.
std::string plain_nodes_xml(const VertexIndex& index, const std::set<size_t>& used_nodes, const std::string& utm,
                            const std::array<double, 4>& lonlat_box) {
    double x_min = 1e18, y_min = 1e18, x_max = -1e18, y_max = -1e18;
    for (size_t v : used_nodes) {
        x_min = std::min(x_min, index.point(v).first);
        x_max = std::max(x_max, index.point(v).first);
        y_min = std::min(y_min, index.point(v).second);
        y_max = std::max(y_max, index.point(v).second);
    }
    auto degrees = [](double v) { return format_significant(v, 6); };
    sumo::XmlWriter nodes("nodes", "Written by crossroads mapbuild from road centre lines.");
    nodes.add("location",
              {{"netOffset", "0.00,0.00"},
               {"convBoundary", fixed2(x_min) + "," + fixed2(y_min) + "," + fixed2(x_max) + "," + fixed2(y_max)},
               {"origBoundary", degrees(lonlat_box[0]) + "," + degrees(lonlat_box[1]) + "," + degrees(lonlat_box[2]) +
                                    "," + degrees(lonlat_box[3])},
               {"projParameter", utm}});
    for (size_t v : used_nodes)
        nodes.add("node", {{"id", "n" + std::to_string(v)},
                           {"x", fixed2(index.point(v).first)},
                           {"y", fixed2(index.point(v).second)}});
    return nodes.text();
}

// Writes SUMO plain nodes and edges in UTM metres with a <location> that names the projection,
// so netconvert keeps the coordinates and writes the projParameter into the net.
void write_plain_xml(const fs::path& map, VectorRoads& input, const MapBuildOptions& options,
                     const fs::path& nodes_path, const fs::path& edges_path) {
    double lon0 = 0, lat0 = 0;
    size_t n = 0;
    double lon_min = 1e9, lat_min = 1e9, lon_max = -1e9, lat_max = -1e9;
    for (const auto& road : input.roads)
        for (const auto& [lon, lat] : road.lonlat) {
            lon0 += lon;
            lat0 += lat;
            ++n;
            lon_min = std::min(lon_min, lon);
            lon_max = std::max(lon_max, lon);
            lat_min = std::min(lat_min, lat);
            lat_max = std::max(lat_max, lat);
        }
    lon0 /= static_cast<double>(n);
    lat0 /= static_cast<double>(n);
    if (lat0 < -80 || lat0 > 84 || lon0 < -180 || lon0 > 180) {
        throw InputError(map.string(), "the map's coordinates are not on the UTM grid (mean lat " +
                                           std::to_string(lat0) + ", lon " + std::to_string(lon0) + ")");
    }
    std::string utm = geom::utm_proj_string(lat0, lon0);
    geom::Projector projector(utm, 0.0, 0.0);
    VertexIndex index(options.merge_tolerance);
    auto users = snap_vertices(input, projector, index);
    if (int joined = join_dangling_ends(input, index, users, options.end_reach); joined > 0) {
        input.warnings.push_back(std::to_string(joined) + " road ends met another road within " +
                                 format_fixed(options.end_reach, 1) +
                                 " m without a shared vertex and were joined to it (a T-junction whose through "
                                 "road has no vertex there)");
    }
    auto is_node = node_vertices(input, users, index.size());
    std::set<size_t> used_nodes;
    std::string edges = plain_edges_xml(input, index, is_node, used_nodes);
    write_file_atomic(nodes_path, plain_nodes_xml(index, used_nodes, utm, {lon_min, lat_min, lon_max, lat_max}));
    write_file_atomic(edges_path, edges);
}

}  // namespace

MapFormat detect_format(const fs::path& map) {
    std::string name = to_lower(map.filename().string());
    if (ends_with(name, ".net.xml")) return MapFormat::sumo_net;
    if (ends_with(name, ".osm") || ends_with(name, ".osm.xml")) return MapFormat::osm;
    for (const char* ext : {".geojson", ".json", ".gpkg", ".shp"})
        if (ends_with(name, ext)) return MapFormat::vector;
    throw UsageError("map " + map.string() +
                     ": unknown format; expected .osm/.osm.xml (OpenStreetMap), .geojson/.json, .gpkg, .shp "
                     "(road centre lines) or .net.xml (a SUMO network)");
}

std::vector<std::pair<std::string, std::string>> default_netconvert_options() {
    return {
        // Drop geometry-only nodes so legs are whole edges, and the short kinks between them do
        // not become junctions.
        {"--geometry.remove", ""},
        // Roundabouts and motorway ramps get their right of way and lane layout.
        {"--roundabouts.guess", ""},
        {"--ramps.guess", ""},
        // One intersection drawn as several nodes (divided roads) becomes one junction: counts are
        // per intersection, not per node.
        {"--junctions.join", ""},
        // Signals from OSM traffic_signals nodes; a signal node beside a junction is moved to it,
        // and the signals of one joined intersection share one program.
        {"--tls.guess-signals", ""},
        {"--tls.discard-simple", ""},
        {"--tls.join", ""},
        // Actuated programs: closer to real US signals than fixed time when no timing is given.
        {"--tls.default-type", "actuated"},
        // Keep the map's ids (OSM node ids in origId) and street names, so count sites can name an
        // OSM node and reports can name streets.
        {"--output.original-names", ""},
        {"--output.street-names", ""},
        // Smooth corners so that turn bearings are measured on real turning paths.
        {"--junctions.corner-detail", "5"},
        // OSM turn:lanes tags give each lane its turns (a left pocket lane only turns left).
        {"--osm.turn-lanes", ""},
        // Only roads cars may use: footways, cycleways, rail and closed roads are dropped.
        {"--keep-edges.by-vclass", "passenger"},
    };
}

const std::vector<std::string>& unknown_vclasses() {
    static const std::vector<std::string> classes{"subway",  "cable_car", "aircraft", "wheelchair",
                                                  "scooter", "drone",     "container"};
    return classes;
}

namespace {

// The attributes of a .net.xml that hold a list of vClasses (lanes and edges: allow, disallow;
// lanes: changeLeft, changeRight, the classes that may change lanes there).
enum class ClassList { allow, disallow, change };
struct ClassListAttribute {
    std::string name;
    ClassList kind;
};
const std::vector<ClassListAttribute>& class_list_attributes() {
    static const std::vector<ClassListAttribute> attributes{{"allow", ClassList::allow},
                                                            {"disallow", ClassList::disallow},
                                                            {"changeLeft", ClassList::change},
                                                            {"changeRight", ClassList::change}};
    return attributes;
}

bool is_unknown_vclass(const std::string& word) {
    return std::find(unknown_vclasses().begin(), unknown_vclasses().end(), word) != unknown_vclasses().end();
}

// The attribute as it is written again without the classes 1.15 lacks ("" when it goes).
std::string without_unknown_classes(const ClassListAttribute& attribute, const std::string& value, char quote) {
    std::string kept;
    for (const auto& word : split(value, ' '))
        if (!word.empty() && !is_unknown_vclass(word)) kept += (kept.empty() ? "" : " ") + word;
    if (!kept.empty()) return " " + attribute.name + "=" + quote + kept + quote;
    switch (attribute.kind) {
        case ClassList::allow:
            return " disallow=" + std::string(1, quote) + "all" + quote;  // only unknown classes
        case ClassList::disallow:
            return "";  // it disallowed nothing 1.15 knows
        case ClassList::change:
            // No class 1.15 knows may change there; SUMO refuses an empty list.
            return " " + attribute.name + "=" + quote + "ignoring" + quote;
    }
    return "";
}

// The class-list attributes of a text in order: each ` NAME="` or ` NAME='`. Each pattern's next
// place is kept and searched again only once passed, so a pattern that is rare (changeLeft) or
// absent costs one scan of the text, not one per attribute found.
class ClassListScanner {
public:
    struct Found {
        size_t at = std::string::npos;
        const ClassListAttribute* attribute = nullptr;
        char quote = '"';
    };
    explicit ClassListScanner(const std::string& text) : m_text(text) {
        for (const auto& attribute : class_list_attributes())
            for (char quote : {'"', '\''}) {
                std::string pattern = " " + attribute.name + "=" + quote;
                m_patterns.push_back({pattern, {text.find(pattern), &attribute, quote}});
            }
    }
    // The first at or after `from`.
    Found next(size_t from) {
        Found best;
        for (auto& [pattern, found] : m_patterns) {
            if (found.at < from) found.at = m_text.find(pattern, from);  // npos is never below
            if (found.at < best.at) best = found;
        }
        return best;
    }

private:
    const std::string& m_text;
    std::vector<std::pair<std::string, Found>> m_patterns;
};

}  // namespace

int strip_unknown_vclasses(std::string& text) {
    int changed = 0;
    std::string out;
    out.reserve(text.size());
    size_t pos = 0;
    ClassListScanner scanner(text);
    for (auto f = scanner.next(0); f.at != std::string::npos; f = scanner.next(pos)) {
        size_t value_start = f.at + f.attribute->name.size() + 3;  // " name=" and the quote
        size_t value_end = text.find(f.quote, value_start);
        if (value_end == std::string::npos) break;
        std::string value = text.substr(value_start, value_end - value_start);
        out.append(text, pos, f.at - pos);
        bool unknown = false;
        for (const auto& word : split(value, ' ')) unknown = unknown || is_unknown_vclass(word);
        if (unknown) {
            ++changed;
            out += without_unknown_classes(*f.attribute, value, f.quote);
        } else {
            out.append(text, f.at, value_end + 1 - f.at);
        }
        pos = value_end + 1;
    }
    out.append(text, pos, std::string::npos);
    text = std::move(out);
    return changed;
}

BuildResult build_network(const MapBuildOptions& options, const fs::path& out_net) {
    BuildResult result;
    result.format = detect_format(options.map);
    if (!fs::exists(options.map)) throw InputError(options.map.string(), "the map file does not exist");
    TemporaryFiles temporaries;

    if (result.format == MapFormat::sumo_net) {
        std::string text = read_file(options.map);
        int changed = strip_unknown_vclasses(text);
        result.vclass_lists_stripped = changed;
        if (changed > 0) {
            result.warnings.push_back(std::to_string(changed) + " allow/disallow lists of " + options.map.string() +
                                      " named vehicle classes SUMO " + sumo::version() +
                                      " does not know (subway cable_car aircraft wheelchair scooter drone container, "
                                      "written by SUMO 1.20+); they were removed so the net loads");
        }
        if (!options.netconvert_options.empty())
            result.warnings.push_back("netconvert options are ignored with an existing .net.xml (it is used as it is)");
        write_file_atomic(out_net, text);
        return result;
    }

    std::vector<std::string> args;
    auto defaults = default_netconvert_options();
    if (result.format == MapFormat::osm) {
        OsmPrepared osm = prepare_osm(options.map, beside(out_net, ".filtered.osm.xml"), temporaries);
        result.roads = osm.roads;
        if (osm.dropped_aisles > 0)
            result.warnings.push_back(std::to_string(osm.dropped_aisles) +
                                      " parking aisles (service=parking_aisle) were left out");
        fs::path types = temporaries.add(beside(out_net, ".service.typ.xml"));
        write_file_atomic(types, service_type_map);
        // Later type files override earlier ones: SUMO's own OSM map, then our service roads.
        fs::path sumo_types = fs::path(std::getenv("SUMO_HOME") ? std::getenv("SUMO_HOME") : "/usr/share/sumo") /
                              "data" / "typemap" / "osmNetconvert.typ.xml";
        args = {"--osm-files", osm.input.string(), "--type-files", sumo_types.string() + "," + types.string()};
    } else {
        VectorRoads roads = read_vector_roads(options.map);
        result.roads = static_cast<int>(roads.roads.size());
        fs::path nodes = temporaries.add(beside(out_net, ".nod.xml"));
        fs::path edges = temporaries.add(beside(out_net, ".edg.xml"));
        write_plain_xml(options.map, roads, options, nodes, edges);
        result.warnings.insert(result.warnings.end(), roads.warnings.begin(), roads.warnings.end());
        args = {"--node-files", nodes.string(), "--edge-files", edges.string()};
        // OSM-only options mean nothing to plain XML input.
        defaults.erase(std::remove_if(defaults.begin(), defaults.end(),
                                      [](const auto& o) { return o.first.rfind("--osm.", 0) == 0; }),
                       defaults.end());
    }
    auto processing = merge_options(defaults, options.netconvert_options);
    args.insert(args.end(), processing.begin(), processing.end());
    fs::path partial = temporaries.add(beside(out_net, ".partial"));
    args.insert(args.end(), {"--output-file", partial.string()});
    sumo::ensure_sumo_home();
    sumo::ToolRun run = sumo::run_tool("netconvert", args);
    // netconvert may exit 0 without a network (e.g. nothing left after its filters): that is
    // netconvert's failure, reported as one (exit 4), not a missing file later.
    if (!fs::is_regular_file(partial)) {
        std::vector<std::string> lines{"exited 0 but wrote no network (--output-file " + out_net.string() + ")"};
        size_t keep = std::min<size_t>(run.output.size(), 11);
        lines.insert(lines.end(), run.output.end() - static_cast<long>(keep), run.output.end());
        throw ToolError("netconvert", 0, lines);
    }
    fs::rename(partial, out_net);
    result.netconvert_args = args;
    return result;
}

}  // namespace crossroads::mapbuild
