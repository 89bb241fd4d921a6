#pragma once
// The fitted demand of a pack (routes.rou.xml: <route> elements and individual <vehicle>s
// sorted by depart, no types) as mix needs it, from one parse of the file (demand::parse_route_document): the
// facts (routes, vehicles, departures) from lib/demand's read_routes(), the one reader of the file, and the XML
// elements kept as they are, so the typed copy differs from the fitted demand only in `type` (departLane,
// departSpeed and anything later steps add stay).
#include "mix/vtypes.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::mix {

struct RoutedVehicle {
    std::string id;
    std::string route;  // the id of a <route> of the file
    double depart = 0;  // inside the count interval it was fitted for (demand::Vehicle)
};

class FittedRoutes {
public:
    // Throws InputError (file, line, field) for what demand::read_routes rejects (XML errors, a
    // vehicle without a known route or a numeric depart) and for what mix cannot type exactly:
    // <flow>/<trip> elements (mix needs individual vehicles), vTypes other than the
    // DEFAULT_VEHTYPE that reconstruct's driver calibration writes (kept in the typed copy, where
    // every vehicle has type hv or rv and so does not use it), a vehicle that already has a type,
    // a file without vehicles.
    static FittedRoutes read(const std::filesystem::path& path);
    ~FittedRoutes();
    FittedRoutes(FittedRoutes&&) noexcept;
    FittedRoutes& operator=(FittedRoutes&&) noexcept;

    const std::vector<RoutedVehicle>& vehicles() const { return m_vehicles; }
    const std::vector<std::string>& route_ids() const { return m_route_ids; }

    // The route file with the two vTypes first and `type` set on every vehicle (is_rv per
    // vehicle, in the order of vehicles()).
    std::string typed_xml(const VehicleType& hv, const VehicleType& rv, const std::vector<bool>& is_rv) const;

private:
    FittedRoutes();
    struct Document;
    std::unique_ptr<Document> m_doc;
    std::vector<RoutedVehicle> m_vehicles;
    std::vector<std::string> m_route_ids;
};

}  // namespace crossroads::mix
