#include "geom/projection.hpp"

#include "core/errors.hpp"
#include "format/csv.hpp"

#include <proj.h>

#include <algorithm>
#include <cmath>

namespace crossroads::geom {

struct Projector::State {
    PJ_CONTEXT* context = nullptr;
    PJ* transform = nullptr;
    double offset_x = 0;
    double offset_y = 0;
    ~State() {
        if (transform) proj_destroy(transform);
        if (context) proj_context_destroy(context);
    }
};

namespace {
const std::string& checked_projection(const net::Network& net) {
    if (!net.location().georeferenced())
        throw InputError(net.path().string(), "the network has no projection (<location projParameter=\"" +
                                                  net.location().proj_parameter +
                                                  "\">), so lat/lon positions cannot be placed in it");
    return net.location().proj_parameter;
}
}  // namespace

Projector::Projector(const net::Network& net)
    : Projector(checked_projection(net), net.location().offset_x, net.location().offset_y) {}

Projector::Projector(const std::string& target_crs, double offset_x, double offset_y)
    : m_state(std::make_unique<State>()) {
    m_state->offset_x = offset_x;
    m_state->offset_y = offset_y;
    m_state->context = proj_context_create();
    // SUMO writes bare PROJ strings; PROJ wants "+type=crs" to read one as a CRS.
    std::string target = target_crs;
    if (target.find("+proj=") != std::string::npos && target.find("+type=crs") == std::string::npos)
        target += " +type=crs";
    PJ* raw = proj_create_crs_to_crs(m_state->context, "EPSG:4326", target.c_str(), nullptr);
    if (!raw)
        throw Error("PROJ cannot build a transformation from EPSG:4326 to '" + target_crs +
                    "': " + proj_context_errno_string(m_state->context, proj_context_errno(m_state->context)));
    // EPSG:4326 is latitude first; normalising makes the input (lon, lat) as everywhere else.
    m_state->transform = proj_normalize_for_visualization(m_state->context, raw);
    proj_destroy(raw);
    if (!m_state->transform) throw Error("PROJ cannot normalise the transformation to '" + target_crs + "'");
}

Projector::~Projector() = default;

net::Point Projector::to_network(double lat, double lon) const {
    PJ_COORD in = proj_coord(lon, lat, 0, 0);
    PJ_COORD out = proj_trans(m_state->transform, PJ_FWD, in);
    if (!std::isfinite(out.xy.x) || !std::isfinite(out.xy.y) || out.xy.x == HUGE_VAL)
        throw Error("PROJ cannot project lat " + format::csv_number(lat, 7) + ", lon " + format::csv_number(lon, 7));
    return {out.xy.x + m_state->offset_x, out.xy.y + m_state->offset_y};
}

std::pair<double, double> Projector::to_geographic(const net::Point& point) const {
    PJ_COORD in = proj_coord(point.x - m_state->offset_x, point.y - m_state->offset_y, 0, 0);
    PJ_COORD out = proj_trans(m_state->transform, PJ_INV, in);
    if (!std::isfinite(out.lp.lam) || out.lp.lam == HUGE_VAL)
        throw Error("PROJ cannot unproject x " + format::csv_number(point.x, 2) + ", y " +
                    format::csv_number(point.y, 2));
    return {out.lp.phi, out.lp.lam};  // normalised: x is longitude, y latitude (in degrees)
}

net::Point project_to_network(const net::Network& net, double lat, double lon) {
    return Projector(net).to_network(lat, lon);
}

std::string utm_proj_string(double lat, double lon) {
    int zone = static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1;
    zone = std::clamp(zone, 1, 60);
    return "+proj=utm +zone=" + std::to_string(zone) + (lat < 0 ? " +south" : "") +
           " +ellps=WGS84 +datum=WGS84 +units=m +no_defs";
}

}  // namespace crossroads::geom
