#pragma once
// From a map to a SUMO network: OpenStreetMap XML (netconvert), road centre lines in GeoJSON,
// GeoPackage or Shapefile (GDAL + PROJ, then netconvert), or an existing .net.xml.
#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::mapbuild {

enum class MapFormat { osm, vector, sumo_net };

// By file name: .osm / .osm.xml -> osm; .net.xml -> sumo_net; .geojson .json .gpkg .shp -> vector.
// Throws UsageError for anything else.
MapFormat detect_format(const std::filesystem::path& map);

struct MapBuildOptions {
    std::filesystem::path map;
    // Extra netconvert options, passed through after the defaults. An option given here replaces
    // the default of the same (long) name, e.g. {"--junctions.corner-detail", "0"}.
    std::vector<std::string> netconvert_options;
    // Node merge tolerance (metres) for centre-line imports: line ends and vertices closer than
    // this are one node.
    double merge_tolerance = 0.5;
    // Centre lines: a road end that no other line shares and that lies this near (metres) another
    // road's line joins it there (a T-junction drawn without a vertex on the through road).
    double end_reach = 2.0;
};

struct BuildResult {
    MapFormat format = MapFormat::osm;
    std::vector<std::string> warnings;         // what was changed or dropped, for reconstruct.json
    std::vector<std::string> netconvert_args;  // the netconvert command line used (empty for .net.xml)
    int roads = 0;                             // road features/ways used from the map
    int vclass_lists_stripped = 0;             // .net.xml: allow/disallow lists cleaned for SUMO 1.15
};

// The processing defaults for intersection studies, name then value ("" for a plain switch),
// in the order they are passed. See the comments in mapbuild.cpp and docs/commands/reconstruct.md.
std::vector<std::pair<std::string, std::string>> default_netconvert_options();

// Writes the network to `out_net` (the directory must exist). Throws InputError for a map that
// cannot be read or holds no roads, ToolError when netconvert fails. Temporary files go beside
// `out_net` and are removed.
BuildResult build_network(const MapBuildOptions& options, const std::filesystem::path& out_net);

// The vClasses SUMO 1.20+ writes that 1.15 does not know.
const std::vector<std::string>& unknown_vclasses();
// Removes those from every vClass list of a .net.xml text (allow, disallow, changeLeft,
// changeRight; in double or single quotes); returns how many attributes changed. An allow list
// left empty becomes disallow="all" (it allowed only them), a disallow list left empty goes, a
// changeLeft/changeRight list left empty becomes "ignoring" (SVC_IGNORING: no class may change
// there; SUMO refuses an empty list).
int strip_unknown_vclasses(std::string& net_text);

}  // namespace crossroads::mapbuild
