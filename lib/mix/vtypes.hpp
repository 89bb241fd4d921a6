#pragma once
// The two vehicle types of a mixed-traffic pack: human-driven vehicles (`hv`) and robot
// vehicles (`rv`). eval reads these ids, so they are fixed. Both follow the Intelligent Driver
// Model; an RV only leaves IDM inside a control zone, where eval takes over.
#include "sumo/xml.hpp"

#include <string>
#include <utility>
#include <vector>

namespace crossroads::mix {

struct VehicleType {
    std::string id;
    // vType attributes in the order they are written (id excluded).
    std::vector<std::pair<std::string, std::string>> attributes;

    const std::string* find(const std::string& name) const;
    // Sets (or replaces) one attribute. Throws UsageError for a name SUMO's vType does not
    // have or a value of the wrong kind (see set_param).
    void set(const std::string& name, const std::string& value);
};

// HV: IDM with SUMO's passenger-car defaults written out, so that the file states them.
VehicleType default_hv();
// RV: the same IDM with the paper's Table 1 accel 2.6 m/s^2 and decel 4.5 m/s^2, and its own colour.
VehicleType default_rv();

// Applies "name=value" (an --hv-param / --rv-param argument). Throws UsageError naming the
// option when it is malformed, unknown or its value is not a number where one is needed.
void set_param(VehicleType& type, const std::string& assignment, const std::string& option);

// Adds `type` as a <vType> element to `xml`.
pugi::xml_node add_vtype(sumo::XmlWriter& xml, const VehicleType& type);

}  // namespace crossroads::mix
