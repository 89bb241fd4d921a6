#pragma once
// Small, dependency-free SVG charts for the HTML reports: a scatter with the y = x line, and
// line charts of several series. Output is a standalone <svg> element (well-formed XML).
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace crossroads::format {

struct ScatterPoint {
    double x = 0;
    double y = 0;
    std::string label;  // shown as a tooltip (<title>)
};

struct ScatterOptions {
    std::string title;
    std::string x_label;
    std::string y_label;
    bool identity_line = true;  // draw y = x
    int width = 560;
    int height = 460;
};

std::string svg_scatter(const std::vector<ScatterPoint>& points, const ScatterOptions& options);

struct Series {
    std::string name;
    std::vector<double> x;
    std::vector<double> y;
};

struct LineOptions {
    std::string title;
    std::string x_label;
    std::string y_label;
    bool markers = true;
    int width = 640;
    int height = 420;
};

std::string svg_lines(const std::vector<Series>& series, const LineOptions& options);

// A map drawn from a network's own geometry (coordinates in metres, y pointing north), fitted
// into the picture with its aspect kept.
using MapPolyline = std::vector<std::pair<double, double>>;
struct MapPath {
    std::vector<MapPolyline> parts;  // one <path> element, one subpath per part
    std::string stroke = "#bbb";
    double width = 1;  // px
    double opacity = 1;
    std::string css_class;
    std::string title;  // tooltip
};
struct MapLabel {
    double x = 0;
    double y = 0;
    std::string text;
};
struct MapLegendItem {
    std::string stroke;
    double width = 4;
    double opacity = 1;
    std::string text;
};
struct MapOptions {
    std::string title;
    std::array<double, 4> bounds{};  // xmin, ymin, xmax, ymax shown (metres)
    int width = 1000;
    int max_height = 760;
    std::vector<MapLegendItem> legend;
};
// Paths are drawn in order (later on top), then the labels (a dot and a haloed text), then a
// legend and a scale bar.
std::string svg_map(const std::vector<MapPath>& paths, const std::vector<MapLabel>& labels, const MapOptions& options);

// A minimal standalone HTML page around `body` (already HTML).
std::string html_page(const std::string& title, const std::string& body);

}  // namespace crossroads::format
