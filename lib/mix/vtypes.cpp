#include "mix/vtypes.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"
#include "sumo/xml.hpp"

#include <algorithm>
#include <set>

namespace crossroads::mix {

namespace {
// vType attributes a user may set, and whether they take a number. Kept to the ones that matter
// for car following and insertion; a typo must fail rather than be written and ignored by SUMO.
const std::vector<std::pair<std::string, bool>>& known_attributes() {
    static const std::vector<std::pair<std::string, bool>> known{{"vClass", false},
                                                                 {"carFollowModel", false},
                                                                 {"laneChangeModel", false},
                                                                 {"color", false},
                                                                 {"accel", true},
                                                                 {"decel", true},
                                                                 {"emergencyDecel", true},
                                                                 {"apparentDecel", true},
                                                                 {"tau", true},
                                                                 {"delta", true},
                                                                 {"stepping", true},
                                                                 {"sigma", true},
                                                                 {"minGap", true},
                                                                 {"length", true},
                                                                 {"width", true},
                                                                 {"maxSpeed", true},
                                                                 {"speedFactor", false},
                                                                 {"speedDev", true},
                                                                 {"actionStepLength", true},
                                                                 {"jmIgnoreFoeProb", true},
                                                                 {"jmIgnoreFoeSpeed", true},
                                                                 {"impatience", true},
                                                                 {"lcStrategic", true},
                                                                 {"lcCooperative", true},
                                                                 {"lcSpeedGain", true},
                                                                 {"lcKeepRight", true},
                                                                 {"probability", true}};
    return known;
}

VehicleType idm(const std::string& id, const std::string& color) {
    // SUMO 1.15's passenger defaults, written out so a reader of the pack sees every value:
    // accel 2.6, decel 4.5, emergencyDecel 9, tau 1 s, IDM delta 4, minGap 2.5 m, length 5 m.
    // One change: IDM's internal integration step `stepping` 0.05 s instead of 0.25 s. With 0.25
    // an IDM vehicle waiting for a gap at a minor link inside the junction (a permissive left)
    // does not stop precisely and rolls past the waiting line into the oncoming stream (SUMO
    // issue #13369, fixed after 1.15). Under tl, 3 seeds: 4-5 such collisions on the demo pack at
    // its own demand with 0.25; 2 on Chattanooga with 0.1 and 7 with 0.1 plus jmTimegapMinor 2;
    // none on any pack with 0.05.
    return VehicleType{id,
                       {{"vClass", "passenger"},
                        {"carFollowModel", "IDM"},
                        {"accel", "2.6"},
                        {"decel", "4.5"},
                        {"emergencyDecel", "9"},
                        {"tau", "1.0"},
                        {"delta", "4"},
                        {"stepping", "0.05"},
                        {"minGap", "2.5"},
                        {"length", "5"},
                        {"maxSpeed", "55.55"},
                        {"color", color}}};
}
}  // namespace

const std::string* VehicleType::find(const std::string& name) const {
    for (const auto& [n, v] : attributes)
        if (n == name) return &v;
    return nullptr;
}

void VehicleType::set(const std::string& name, const std::string& value) {
    for (auto& [n, v] : attributes)
        if (n == name) {
            v = value;
            return;
        }
    attributes.emplace_back(name, value);
}

VehicleType default_hv() {
    return idm("hv", "yellow");
}
// The paper's RV accelerates with a_max and brakes with 4.5 m/s^2 (Table 1); outside the
// control zone it follows IDM with those values.
VehicleType default_rv() {
    return idm("rv", "red");
}

void set_param(VehicleType& type, const std::string& assignment, const std::string& option) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError(option + " '" + assignment + "': expected NAME=VALUE, e.g. accel=2.0");
    std::string name = trim(assignment.substr(0, eq));
    std::string value = trim(assignment.substr(eq + 1));
    const auto& known = known_attributes();
    auto it = std::find_if(known.begin(), known.end(), [&](const auto& k) { return k.first == name; });
    if (it == known.end()) {
        std::string names;
        for (const auto& k : known) names += (names.empty() ? "" : " ") + k.first;
        throw UsageError(option + " '" + assignment + "': unknown vType attribute '" + name + "' (known: " + names +
                         ")");
    }
    if (value.empty()) throw UsageError(option + " '" + assignment + "': empty value");
    if (it->second) {
        auto number = parse_double(value);
        if (!number) throw UsageError(option + " '" + assignment + "': '" + value + "' is not a number");
        if (*number < 0) throw UsageError(option + " '" + assignment + "': must not be negative");
    }
    type.set(name, value);
}

pugi::xml_node add_vtype(sumo::XmlWriter& xml, const VehicleType& type) {
    pugi::xml_node vtype = xml.add("vType");
    vtype.append_attribute("id") = type.id.c_str();
    for (const auto& [name, value] : type.attributes) vtype.append_attribute(name.c_str()) = value.c_str();
    return vtype;
}

}  // namespace crossroads::mix
