#include "geh/corridor_map.hpp"

#include "format/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace crossroads::geh {

namespace {

constexpr double approach_metres = 150;  // how much of an approach is coloured, at most
constexpr double margin_metres = 120;    // around the counted junctions and approaches

// The middle lane's shape: the lanes lie right of the road's centre line, so the two directions
// of a road are drawn apart.
Polyline edge_line(const net::Edge& e) {
    if (e.lanes.empty()) return e.shape;
    return e.lanes[e.lanes.size() / 2].shape;
}

double length_of(const Polyline& p) {
    double s = 0;
    for (size_t k = 1; k < p.size(); ++k) s += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
    return s;
}

// The last `metres` of a polyline.
Polyline tail(const Polyline& p, double metres) {
    if (p.size() < 2) return p;
    Polyline out{p.back()};
    double left = metres;
    for (size_t k = p.size() - 1; k > 0 && left > 0; --k) {
        double d = std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
        if (d >= left) {
            double t = left / d;
            out.push_back({p[k].x + (p[k - 1].x - p[k].x) * t, p[k].y + (p[k - 1].y - p[k].y) * t});
            break;
        }
        out.push_back(p[k - 1]);
        left -= d;
    }
    std::reverse(out.begin(), out.end());
    return out;
}

// The approach's link up to and including from_edge, as one line, its stop-line end kept.
Polyline approach_line(const net::Network& net, const DiagnosisPlan& plan, const std::string& from_edge) {
    Polyline line;
    for (const auto& link : plan.links) {
        auto at = std::find(link.edges.begin(), link.edges.end(), from_edge);
        if (at == link.edges.end()) continue;
        for (auto it = link.edges.begin(); it != at + 1; ++it) {
            auto part = edge_line(*net.find_edge(*it));
            line.insert(line.end(), part.begin(), part.end());
        }
        break;
    }
    double total = length_of(line);
    return tail(line, std::min(approach_metres, std::max(40.0, 0.6 * total)));
}

void grow(std::array<double, 4>& b, const net::Point& p) {
    b[0] = std::min(b[0], p.x);
    b[1] = std::min(b[1], p.y);
    b[2] = std::max(b[2], p.x);
    b[3] = std::max(b[3], p.y);
}

bool inside(const std::array<double, 4>& b, const Polyline& line) {
    return std::any_of(line.begin(), line.end(),
                       [&](const net::Point& p) { return p.x >= b[0] && p.x <= b[2] && p.y >= b[1] && p.y <= b[3]; });
}

format::MapPolyline to_map(const Polyline& line) {
    format::MapPolyline out;
    for (const auto& p : line) out.emplace_back(p.x, p.y);
    return out;
}

}  // namespace

MapGeometry map_geometry(const net::Network& net, const movements::MovementTable& movements,
                         const DiagnosisPlan& plan) {
    MapGeometry map;
    map.bounds = {1e300, 1e300, -1e300, -1e300};
    std::set<std::pair<std::string, std::string>> drawn;
    for (const auto& m : movements.rows) {
        if (const auto* j = net.find_junction(m.junction); j && !map.sites.count(m.intersection)) {
            map.sites[m.intersection] = j->position;
            grow(map.bounds, j->position);
        }
        if (!drawn.insert({m.intersection + "\n" + m.approach, m.from_edge}).second) continue;
        auto line = approach_line(net, plan, m.from_edge);
        for (const auto& p : line) grow(map.bounds, p);
        map.approaches[{m.intersection, m.approach}].push_back(std::move(line));
    }
    if (map.sites.empty()) return map;
    map.bounds = {map.bounds[0] - margin_metres, map.bounds[1] - margin_metres, map.bounds[2] + margin_metres,
                  map.bounds[3] + margin_metres};
    for (const auto& link : plan.links)
        for (const auto& id : link.edges) map.link_edges[id] = edge_line(*net.find_edge(id));
    for (const auto& e : net.edges())
        if (e.function == net::EdgeFunction::normal && e.allows_passenger() && inside(map.bounds, edge_line(e)))
            map.roads.push_back(edge_line(e));
    return map;
}

const char* geh_colour(double geh) {
    return geh < 5 ? "#2ca02c" : geh < 10 ? "#f0a202" : "#d62728";
}

std::string corridor_map_svg(const MapGeometry& map, const std::vector<ComparisonRow>& rows,
                             const std::vector<std::string>& spillback_edges) {
    std::vector<format::MapPath> paths;
    format::MapPath roads;
    for (const auto& r : map.roads) roads.parts.push_back(to_map(r));
    roads.width = 1.2;
    roads.css_class = "road";
    paths.push_back(std::move(roads));
    for (const auto& edge : spillback_edges)
        if (auto it = map.link_edges.find(edge); it != map.link_edges.end())
            paths.push_back({{to_map(it->second)}, "#7b2cbf", 13, 0.45, "spillback", "queue spilled back on " + edge});
    for (const auto& [key, lines] : map.approaches) {
        double worst = 0;
        std::string title = key.first + " " + key.second + ":";
        for (const auto& r : rows)
            if (r.whole_period && r.intersection == key.first && r.approach == key.second) {
                worst = std::max(worst, r.geh());
                char b[160];
                std::snprintf(b, sizeof b, " %c observed %.0f, simulated %.0f veh/h, GEH %.2f;", r.movement,
                              r.observed_hourly(), r.simulated_hourly(), r.geh());
                title += b;
            }
        format::MapPath p{{}, geh_colour(worst), 6, 1, "approach", title};
        for (const auto& l : lines) p.parts.push_back(to_map(l));
        paths.push_back(std::move(p));
    }
    std::vector<format::MapLabel> labels;
    for (const auto& [site, at] : map.sites) labels.push_back({at.x, at.y, site});
    format::MapOptions o;
    o.title = "Corridor: counted approaches by GEH over the period (worst movement)";
    o.bounds = map.bounds;
    o.legend = {{geh_colour(0), 5, 1, "GEH < 5"},
                {geh_colour(5), 5, 1, "5 <= GEH < 10"},
                {geh_colour(10), 5, 1, "GEH >= 10"},
                {"#7b2cbf", 11, 0.45, "queue spilled back"},
                {"#bbb", 1.5, 1, "other roads"}};
    return format::svg_map(paths, labels, o);
}

}  // namespace crossroads::geh
