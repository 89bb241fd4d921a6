#include "mix/routes.hpp"

#include "core/errors.hpp"
#include "demand/vehicles.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <set>
#include <sstream>

namespace crossroads::mix {
namespace fs = std::filesystem;

struct FittedRoutes::Document {
    std::unique_ptr<demand::RouteDocument> parsed;  // the one parse of the file
    std::vector<pugi::xml_node> vehicle_nodes;
};

FittedRoutes::FittedRoutes() : m_doc(std::make_unique<Document>()) {}
FittedRoutes::~FittedRoutes() = default;
FittedRoutes::FittedRoutes(FittedRoutes&&) noexcept = default;
FittedRoutes& FittedRoutes::operator=(FittedRoutes&&) noexcept = default;

FittedRoutes FittedRoutes::read(const fs::path& path) {
    const std::string name = path.string();
    FittedRoutes file;
    auto& doc = *file.m_doc;
    doc.parsed = demand::parse_route_document(path);
    // the facts (routes, vehicles, departures) from demand's reader, the elements from the same parse
    auto facts = demand::read_routes(*doc.parsed);
    for (auto node : doc.parsed->xml.child("routes").children()) {
        std::string tag = node.name();
        long line = doc.parsed->line_of(node);
        if (tag == "vehicle") {
            if (node.attribute("type"))
                throw InputError(name, line, "type",
                                 std::string("vehicle '") + node.attribute("id").value() +
                                     "' already has a type; the fitted demand has none and mix sets hv/rv");
            doc.vehicle_nodes.push_back(node);
        } else if (tag == "flow" || tag == "trip" || tag == "personFlow" || tag == "person") {
            throw InputError(name, line, "",
                             "<" + tag + "> found: mix needs the individual <vehicle>s that reconstruct writes");
        } else if (tag == "vType" && std::string(node.attribute("id").value()) == "DEFAULT_VEHTYPE") {
            continue;  // reconstruct's calibrated drivers for untyped vehicles; hv and rv are mix's own
        } else if (tag == "vType" || tag == "vTypeDistribution") {
            throw InputError(name, line, "",
                             "<" + tag + "> found: the fitted demand has no types; mix writes hv and rv");
        }
    }
    if (facts.vehicles.empty()) throw InputError(name, "no vehicles");
    // read_routes takes every <vehicle> of the same parse, in file order
    std::set<std::string> ids;
    for (std::size_t i = 0; i < facts.vehicles.size(); ++i) {
        const auto& v = facts.vehicles[i];
        if (!ids.insert(v.id).second)
            throw InputError(name, doc.parsed->line_of(doc.vehicle_nodes[i]), "id",
                             "vehicle '" + v.id + "' appears twice");
        file.m_vehicles.push_back({v.id, v.route, v.depart});
    }
    for (const auto& r : facts.routes) file.m_route_ids.push_back(r.id);
    return file;
}

std::string FittedRoutes::typed_xml(const VehicleType& hv, const VehicleType& rv,
                                    const std::vector<bool>& is_rv) const {
    if (is_rv.size() != m_vehicles.size()) throw Error("typed_xml: one flag per vehicle needed");
    for (std::size_t i = 0; i < m_doc->vehicle_nodes.size(); ++i) {
        auto node = m_doc->vehicle_nodes[i];
        auto attr = node.attribute("type");
        if (!attr) attr = node.insert_attribute_after("type", node.attribute("id"));
        attr.set_value(is_rv[i] ? rv.id.c_str() : hv.id.c_str());
    }
    sumo::XmlWriter xml("routes", "written by crossroads mix: the pack's fitted demand with vehicle types hv and rv");
    add_vtype(xml, hv);
    add_vtype(xml, rv);
    for (auto node : m_doc->parsed->xml.child("routes").children())
        if (node.type() == pugi::node_element) xml.add_element(node);
    std::string text = xml.text();
    // Leave the document as it was read, so a second call starts from the same state.
    for (auto node : m_doc->vehicle_nodes) node.remove_attribute("type");
    return text;
}

}  // namespace crossroads::mix
