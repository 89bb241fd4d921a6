#include "eval/lights_off.hpp"

#include "core/errors.hpp"

#include <libsumo/libsumo.h>

namespace crossroads::eval {

LightsOff parse_lights_off(const std::string& text) {
    if (text == "allway") return LightsOff::allway;
    if (text == "priority") return LightsOff::priority;
    if (text == "all-green") return LightsOff::all_green;
    throw UsageError("--notl: expected allway, priority or all-green, got '" + text + "'");
}

const char* lights_off_name(LightsOff mode) {
    switch (mode) {
        case LightsOff::allway:
            return "allway";
        case LightsOff::priority:
            return "priority";
        case LightsOff::all_green:
            return "all-green";
    }
    return "?";
}

std::string lights_off_state(LightsOff mode, size_t links) {
    switch (mode) {
        case LightsOff::allway:
            return std::string(links, 's');
        case LightsOff::all_green:
            return std::string(links, 'G');
        case LightsOff::priority:
            break;
    }
    return {};
}

void switch_lights_off(LightsOff mode) {
    for (const auto& tl : libsumo::TrafficLight::getIDList()) {
        if (mode == LightsOff::priority) {
            libsumo::TrafficLight::setProgram(tl, "off");
            continue;
        }
        size_t links = libsumo::TrafficLight::getRedYellowGreenState(tl).size();
        libsumo::TrafficLight::setRedYellowGreenState(tl, lights_off_state(mode, links));
    }
}

}  // namespace crossroads::eval
