#include "format/svg.hpp"

#include "core/xml.hpp"

#include "core/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace crossroads::format {

namespace {

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

std::string num(double v) {
    return format_fixed(v, 2);
}

// A "nice" tick step for a range, 1, 2 or 5 times a power of ten.
double tick_step(double range, int ticks = 5) {
    if (range <= 0) return 1;
    double raw = range / ticks;
    double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double norm = raw / mag;
    double step = norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10;
    return step * mag;
}

struct Frame {
    double x0, x1, y0, y1;  // data range
    int width, height;
    int left = 64, right = 16, top = 36, bottom = 52;
    double px(double x) const { return left + (x - x0) / (x1 - x0) * (width - left - right); }
    double py(double y) const { return height - bottom - (y - y0) / (y1 - y0) * (height - top - bottom); }
};

std::string tick_label(double v) {
    if (std::fabs(v) >= 100 || std::fabs(v - std::round(v)) < 1e-9) return format_fixed(v, 0);
    return format_significant(v, 2);
}

void axes(std::ostringstream& s, const Frame& f, const std::string& title, const std::string& xl,
          const std::string& yl) {
    s << "<rect x=\"0\" y=\"0\" width=\"" << f.width << "\" height=\"" << f.height << "\" fill=\"white\"/>\n";
    s << "<text x=\"" << f.width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << xml_escape(title)
      << "</text>\n";
    double xs = tick_step(f.x1 - f.x0), ys = tick_step(f.y1 - f.y0);
    for (double x = std::ceil(f.x0 / xs) * xs; x <= f.x1 + 1e-9; x += xs) {
        s << "<line x1=\"" << num(f.px(x)) << "\" y1=\"" << num(f.py(f.y0)) << "\" x2=\"" << num(f.px(x)) << "\" y2=\""
          << num(f.py(f.y1)) << "\" stroke=\"#eee\"/>\n";
        s << "<text x=\"" << num(f.px(x)) << "\" y=\"" << num(f.py(f.y0) + 16)
          << "\" text-anchor=\"middle\" font-size=\"11\">" << tick_label(x) << "</text>\n";
    }
    for (double y = std::ceil(f.y0 / ys) * ys; y <= f.y1 + 1e-9; y += ys) {
        s << "<line x1=\"" << num(f.px(f.x0)) << "\" y1=\"" << num(f.py(y)) << "\" x2=\"" << num(f.px(f.x1))
          << "\" y2=\"" << num(f.py(y)) << "\" stroke=\"#eee\"/>\n";
        s << "<text x=\"" << num(f.px(f.x0) - 6) << "\" y=\"" << num(f.py(y) + 4)
          << "\" text-anchor=\"end\" font-size=\"11\">" << tick_label(y) << "</text>\n";
    }
    s << "<rect x=\"" << f.left << "\" y=\"" << f.top << "\" width=\"" << f.width - f.left - f.right << "\" height=\""
      << f.height - f.top - f.bottom << "\" fill=\"none\" stroke=\"#333\"/>\n";
    s << "<text x=\"" << (f.left + f.width - f.right) / 2 << "\" y=\"" << f.height - 12
      << "\" text-anchor=\"middle\" font-size=\"12\">" << xml_escape(xl) << "</text>\n";
    s << "<text x=\"16\" y=\"" << (f.top + f.height - f.bottom) / 2 << "\" text-anchor=\"middle\" font-size=\"12\" "
      << "transform=\"rotate(-90 16 " << (f.top + f.height - f.bottom) / 2 << ")\">" << xml_escape(yl) << "</text>\n";
}

}  // namespace

std::string svg_scatter(const std::vector<ScatterPoint>& points, const ScatterOptions& o) {
    double hi = 1;
    for (const auto& p : points) hi = std::max({hi, p.x, p.y});
    hi *= 1.05;
    Frame f{0, hi, 0, hi, o.width, o.height};
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.width << "\" height=\"" << o.height
      << "\" viewBox=\"0 0 " << o.width << " " << o.height << "\" font-family=\"sans-serif\">\n";
    axes(s, f, o.title, o.x_label, o.y_label);
    if (o.identity_line) {
        s << "<line class=\"identity\" x1=\"" << num(f.px(0)) << "\" y1=\"" << num(f.py(0)) << "\" x2=\""
          << num(f.px(hi)) << "\" y2=\"" << num(f.py(hi)) << "\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
    }
    for (const auto& p : points) {
        s << "<circle class=\"point\" cx=\"" << num(f.px(p.x)) << "\" cy=\"" << num(f.py(p.y))
          << "\" r=\"3\" fill=\"#1f77b4\" fill-opacity=\"0.6\"><title>" << xml_escape(p.label) << "</title></circle>\n";
    }
    s << "</svg>\n";
    return s.str();
}

std::string svg_lines(const std::vector<Series>& series, const LineOptions& o) {
    double x0 = 1e300, x1 = -1e300, y1 = 0;
    for (const auto& se : series)
        for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
            if (!std::isfinite(se.y[i])) continue;
            x0 = std::min(x0, se.x[i]);
            x1 = std::max(x1, se.x[i]);
            y1 = std::max(y1, se.y[i]);
        }
    if (x0 > x1) x0 = 0, x1 = 1;
    if (x1 == x0) x1 = x0 + 1;
    if (y1 <= 0) y1 = 1;
    y1 *= 1.08;
    Frame f{x0, x1, 0, y1, o.width, o.height};
    f.right = 150;
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.width << "\" height=\"" << o.height
      << "\" viewBox=\"0 0 " << o.width << " " << o.height << "\" font-family=\"sans-serif\">\n";
    axes(s, f, o.title, o.x_label, o.y_label);
    for (size_t k = 0; k < series.size(); ++k) {
        const auto& se = series[k];
        const char* colour = kPalette[k % 8];
        s << "<polyline class=\"series\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\" points=\"";
        for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i)
            if (std::isfinite(se.y[i])) s << num(f.px(se.x[i])) << "," << num(f.py(se.y[i])) << " ";
        s << "\"/>\n";
        if (o.markers && se.x.size() <= 60) {
            for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i)
                if (std::isfinite(se.y[i]))
                    s << "<circle cx=\"" << num(f.px(se.x[i])) << "\" cy=\"" << num(f.py(se.y[i]))
                      << "\" r=\"2.5\" fill=\"" << colour << "\"/>\n";
        }
        double ly = f.top + 14 + 18.0 * static_cast<double>(k);
        s << "<line x1=\"" << o.width - f.right + 10 << "\" y1=\"" << num(ly) << "\" x2=\"" << o.width - f.right + 30
          << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
        s << "<text x=\"" << o.width - f.right + 34 << "\" y=\"" << num(ly + 4) << "\" font-size=\"11\">"
          << xml_escape(se.name) << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

std::string html_page(const std::string& title, const std::string& body) {
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + xml_escape(title) +
           "</title>\n<style>\nbody{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}\n"
           "th{background:#f4f4f4}td:first-child,th:first-child{text-align:left}.fail{color:#b00}.pass{color:#070}\n"
           "</style>\n</head>\n<body>\n<h1>" +
           xml_escape(title) + "</h1>\n" + body + "\n</body>\n</html>\n";
}

}  // namespace crossroads::format

namespace crossroads::format {

namespace {

// Metres to pixels: one scale for both axes, y flipped, centred in the drawing area.
struct MapFrame {
    double x0, y0, scale, left, top, w, h;
    double px(double x) const { return left + (x - x0) * scale; }
    double py(double y) const { return top + h - (y - y0) * scale; }
};

MapFrame map_frame(const MapOptions& o, int& height) {
    const double top = 32, bottom = 40, side = 12;
    double mw = std::max(1.0, o.bounds[2] - o.bounds[0]), mh = std::max(1.0, o.bounds[3] - o.bounds[1]);
    double w = o.width - 2 * side;
    double scale = w / mw;
    double h = mh * scale;
    if (h > o.max_height - top - bottom) {
        h = o.max_height - top - bottom;
        scale = h / mh;
    }
    h = std::max(h, 160.0);
    height = static_cast<int>(std::ceil(top + h + bottom));
    double left = side + (w - mw * scale) / 2, ytop = top + (h - mh * scale) / 2;
    return {o.bounds[0], o.bounds[1], scale, left, ytop, mw * scale, mh * scale};
}

// A round length for the scale bar, about a fifth of the width.
double scale_length(double metres) {
    double step = tick_step(metres / 5, 1);
    return step > 0 ? step : 1;
}

}  // namespace

std::string svg_map(const std::vector<MapPath>& paths, const std::vector<MapLabel>& labels, const MapOptions& o) {
    int height = 0;
    MapFrame f = map_frame(o, height);
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"map\" width=\"" << o.width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << o.width << " " << height << "\" font-family=\"sans-serif\">\n";
    s << "<rect x=\"0\" y=\"0\" width=\"" << o.width << "\" height=\"" << height << "\" fill=\"white\"/>\n";
    s << "<text x=\"" << o.width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << xml_escape(o.title)
      << "</text>\n";
    // Roads that leave the shown area are cut at its border, not drawn over the title and legend.
    s << "<clipPath id=\"map-area\"><rect x=\"0\" y=\"" << num(f.top - 4) << "\" width=\"" << o.width << "\" height=\""
      << num(f.h + 8) << "\"/></clipPath>\n<g clip-path=\"url(#map-area)\">\n";
    for (const auto& p : paths) {
        s << "<path";
        if (!p.css_class.empty()) s << " class=\"" << xml_escape(p.css_class) << "\"";
        s << " fill=\"none\" stroke=\"" << p.stroke << "\" stroke-width=\"" << num(p.width)
          << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
        if (p.opacity < 1) s << " stroke-opacity=\"" << num(p.opacity) << "\"";
        s << " d=\"";
        for (const auto& part : p.parts)
            for (size_t k = 0; k < part.size(); ++k)
                s << (k ? "L" : "M") << num(f.px(part[k].first)) << "," << num(f.py(part[k].second)) << " ";
        s << "\">";
        if (!p.title.empty()) s << "<title>" << xml_escape(p.title) << "</title>";
        s << "</path>\n";
    }
    s << "</g>\n";
    for (const auto& l : labels) {
        double x = f.px(l.x), y = f.py(l.y);
        s << "<circle class=\"site\" cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"4\" fill=\"#222\"/>\n";
        s << "<text class=\"site-label\" x=\"" << num(x + 7) << "\" y=\"" << num(y - 7) << "\" font-size=\"13\" "
          << "font-weight=\"bold\" fill=\"#111\" stroke=\"white\" stroke-width=\"4\" paint-order=\"stroke\">"
          << xml_escape(l.text) << "</text>\n";
    }
    double lx = 12, ly = height - 14.0;
    for (const auto& item : o.legend) {
        s << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << num(lx + 22) << "\" y2=\""
          << num(ly - 4) << "\" stroke=\"" << item.stroke << "\" stroke-width=\"" << num(item.width) << "\"";
        if (item.opacity < 1) s << " stroke-opacity=\"" << num(item.opacity) << "\"";
        s << "/>\n<text x=\"" << num(lx + 27) << "\" y=\"" << num(ly) << "\" font-size=\"11\">" << xml_escape(item.text)
          << "</text>\n";
        lx += 38 + 6.2 * static_cast<double>(item.text.size());
    }
    double metres = scale_length((o.width - 24) / f.scale);
    double bar = metres * f.scale, bx = o.width - 16 - bar;
    s << "<line x1=\"" << num(bx) << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << num(bx + bar) << "\" y2=\""
      << num(ly - 4) << "\" stroke=\"#333\" stroke-width=\"2\"/>\n<text x=\"" << num(bx + bar / 2) << "\" y=\""
      << num(ly - 8) << "\" text-anchor=\"middle\" font-size=\"11\">" << tick_label(metres) << " m</text>\n";
    s << "</svg>\n";
    return s.str();
}

}  // namespace crossroads::format
