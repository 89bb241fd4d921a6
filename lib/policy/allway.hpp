#pragma once
// The all-way stop of a dark signal (eval --notl allway), for the vehicles no policy commands.
// SUMO's 's' state is meant to make every vehicle halt at the line (at 1 s steps some roll over
// it at 4 m/s, measured on the cross pack), and then lets it go by the junction's
// <request> response rows, and at a signalised junction those only order links that share a green
// in netconvert's program: foes the program keeps apart never yield to each other, and drive into
// each other once the light is dark (measured on tests/eval/packs/cross). So the runner adds the
// rule of an all-way stop: a lane's leader at the line (standing, or slower than a start from it)
// enters only when no vehicle inside
// the junction, entering it or admitted before it this step is on a stream that conflicts with
// its own (the net's foes), and the one that has waited longest goes first.
#include "policy/snapshot.hpp"
#include "policy/streams.hpp"

#include <vector>

namespace crossroads::policy {

inline constexpr double kAllwayLineReach = 3.0;   // m before the stop line: "at the line"
inline constexpr double kAllwayStartSpeed = 3.0;  // m/s: slower at the line is stopping or starting

// `junction` must be built with ConflictSource::net. `stopped[i]`: zone vehicle i has stood at
// the line (within kAllwayLineReach) in this passage. `commanded[i]` (may be empty): it follows
// its policy's `actions[i]` this step; a Go at the line counts as entering. Sets hold[i] = 1 for
// each zone vehicle that must brake for the line (a leader that has not stood there yet, unless
// it is already too fast and close to stop) or stay at it this step.
void allway_hold(const ControlledJunction& junction, const JunctionSnapshot& snapshot,
                 const std::vector<uint8_t>& stopped, const std::vector<uint8_t>& commanded,
                 const std::vector<Action>& actions, std::vector<uint8_t>& hold);

}  // namespace crossroads::policy
