#pragma once
// Geographic positions (WGS 84) to a network's own coordinates and back, with PROJ: the one
// projection every stage uses (sites placed by lat/lon, GIS maps imported by mapbuild).
#include "net/network.hpp"

#include <memory>
#include <string>
#include <utility>

namespace crossroads::geom {

// WGS 84 to network coordinates with PROJ: projected with the net's <location projParameter>,
// then + netOffset. Throws InputError naming the net when it has no projection ("!").
net::Point project_to_network(const net::Network& net, double lat, double lon);

// The same with the transformation kept, for many points (creating one costs about a millisecond).
// The target may also be any PROJ string or "EPSG:xxxx" with an offset, e.g. UTM for a map import.
class Projector {
public:
    explicit Projector(const net::Network& net);
    Projector(const std::string& target_crs, double offset_x, double offset_y);
    ~Projector();
    Projector(const Projector&) = delete;
    Projector& operator=(const Projector&) = delete;

    net::Point to_network(double lat, double lon) const;
    // Network coordinates back to (lat, lon).
    std::pair<double, double> to_geographic(const net::Point& point) const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

// "+proj=utm +zone=Z [+south] +ellps=WGS84 +datum=WGS84 +units=m +no_defs" for a WGS 84 position,
// the string netconvert writes for --proj.utm.
std::string utm_proj_string(double lat, double lon);

}  // namespace crossroads::geom
