#pragma once
// The corridor map of report.html: the network drawn from its own lane geometry, each counted
// approach coloured by its GEH over the period (the worst of its movements: green < 5, amber
// 5-10, red >= 10), the links where queues spilled back marked, the intersections labelled by
// their site id. The geometry is taken from the net once (evaluate) and drawn when the report is
// written, so the report needs no network.
#include "geh/diagnosis.hpp"
#include "geh/geh.hpp"
#include "net/network.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace crossroads::geh {

using Polyline = std::vector<net::Point>;

struct MapGeometry {
    std::array<double, 4> bounds{};  // xmin, ymin, xmax, ymax shown
    std::vector<Polyline> roads;     // passenger edges inside the bounds (background)
    std::map<std::pair<std::string, std::string>, std::vector<Polyline>>
        approaches;                              // (site, approach) -> its stop-line stretch
    std::map<std::string, Polyline> link_edges;  // every edge of a watched link
    std::map<std::string, net::Point> sites;     // site -> its junction's position
    bool empty() const { return sites.empty(); }
};

MapGeometry map_geometry(const net::Network& net, const movements::MovementTable& movements, const DiagnosisPlan& plan);

// GEH colour classes of the map and their colours.
const char* geh_colour(double geh);

// The SVG: one <path class="approach"> per counted approach, one <path class="spillback"> per
// edge where a queue spilled back.
std::string corridor_map_svg(const MapGeometry& map, const std::vector<ComparisonRow>& rows,
                             const std::vector<std::string>& spillback_edges);

}  // namespace crossroads::geh
