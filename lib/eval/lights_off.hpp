#pragma once
// What "no traffic lights" means (eval --notl MODE, policy-runner.md "Lights off"): the notl
// policy, the RV policies and a blackout switch every light of the pack off in one of three ways.
#include <string>

namespace crossroads::eval {

enum class LightsOff {
    // Every link shows 's' (SUMO's stop-sign state): each vehicle halts at the line, then goes
    // by the junction's right of way (its <request> response rows). A dark signal as the law
    // treats it: an all-way stop.
    allway,
    // SUMO's "off" program: links show 'O'/'o', the junction's priority rules without a stop.
    priority,
    // Every link shows 'G': no link yields, so vehicles ignore each other inside the junction
    // (the paper's published code); the collisions this makes are counted.
    all_green,
};

// "allway", "priority", "all-green". Throws UsageError naming --notl.
LightsOff parse_lights_off(const std::string& text);
const char* lights_off_name(LightsOff mode);

// The state every link of a light with `links` links shows under `mode` (empty for priority,
// which is a program, not a state).
std::string lights_off_state(LightsOff mode, size_t links);

// Switches every traffic light of the running libsumo simulation off as `mode` says. The state
// set with setRedYellowGreenState holds until the program is changed again.
void switch_lights_off(LightsOff mode);

}  // namespace crossroads::eval
