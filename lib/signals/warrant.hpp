#pragma once
// Whether a counted junction that the map leaves without a traffic light can carry its counts
// under priority rules (two-way stop control). Without a timing file a junction's control comes
// from the map, and maps miss lights (OpenStreetMap's highway=traffic_signals is often absent):
// Chattanooga's Lifestyle Way carries 3,600 veh/h through it in the evening peak, and as a
// priority junction its side streets found no gaps (300 min of spill-back, 579 vehicles never
// inserted). Its counts prove the flows were served, which a stop sign could not have done.
//
// The test is the potential capacity of each minor-street movement of the Highway Capacity
// Manual (6th ed., ch. 20, two-way stop-controlled intersections; the gap-acceptance model of
// Harders):
//     c_p = v_c exp(-v_c t_c / 3600) / (1 - exp(-v_c t_f / 3600))
// with the HCM's base critical headway t_c and follow-up headway t_f for a two-lane major
// street (major left 4.1 / 2.2 s, minor right 6.2 / 3.3, minor through 6.5 / 4.0, minor left
// 7.1 / 3.5) and its conflicting flows v_c without pedestrians:
//     major left:    opposing major through + right;
//     minor right:   the near major approach's through + half its right;
//     minor through: 2 x both major lefts + both major throughs + half both major rights;
//     minor left:    that, plus half the opposing minor through and right.
// Impedance between ranks is left out, so the capacity is, if anything, too high: a junction
// is called overloaded only when some movement exceeds even that.
#include "signals/resplit.hpp"

#include <optional>
#include <string>

namespace crossroads::signals {

// The movement that overloads a stop-controlled junction most (the largest volume / capacity).
struct StopOverload {
    std::string movement;    // a lane group column, e.g. "NBL"
    double volume = 0;       // its counted flow, veh/h
    double conflicting = 0;  // v_c, veh/h
    double capacity = 0;     // c_p, veh/h
};

// The potential capacity above, veh/h; v_c 0 gives 3600 / t_f.
double potential_capacity(double conflicting, double critical_headway, double follow_up);

// For counted flows (approaches NB, SB, EB, WB; movements L, T, R, U) of a junction taken as a
// two-way stop: the major street is the axis with the larger total counted flow. Returns the
// movement whose counted flow is above its potential capacity by the largest ratio, or nullopt
// when every movement fits (or the approaches are not the four bounds).
std::optional<StopOverload> stop_control_overload(const GroupVolumes& flows);

}  // namespace crossroads::signals
