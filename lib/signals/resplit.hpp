#pragma once
// Re-timing a plan's splits for counted volumes, as Synchro's split optimiser does for its own
// volumes: the cycle, the ring-and-barrier structure, the phase order, the minimum greens and
// the clearances stay; the green is shared out by the flow ratios of the counted period.
//
// A timing file is often a single design plan made for other volumes (the Chattanooga file: one
// plan, its Volume rows "from a different, older peak-hour study"), and its splits can then
// hold less than the counted flow: at the I-75 SB ramps the off-ramp phase has 23 s of 100,
// about 300 veh/h for a single left-turn lane that counts 425 veh/h in the PM peak.
//
// Flow ratios: each lane group's counted flow (veh/h, U-turns with the left) over its lanes
// times `saturation_per_lane`; a turn without lanes of its own joins the through group it
// shares (Lanes, Shared). A phase's ratio is the largest of the groups it serves, protected or
// permitted. The split is Webster's, g = (C - L) y / Y, which runs every critical phase at the
// same degree of saturation: the cycle less the critical rings' clearances is shared by the
// barriers in proportion to their critical rings' summed ratios, and each ring's green by its
// phases' ratios; a phase whose share is below its minimum green keeps the minimum and the
// others share the rest (a barrier likewise keeps its rings' minimums). The result is written
// as MaxGreen, from which the programs are built (programs.hpp).
#include "signals/utdf.hpp"

#include <map>
#include <string>
#include <vector>

namespace crossroads::signals {

// Counted flow per lane group column of one intersection ("NBL" -> veh/h).
using GroupVolumes = std::map<std::string, double>;

struct ResplitOptions {
    double saturation_per_lane = 1800;  // veh/h of green per lane
    // A left turn that runs permitted only waits for gaps in the opposing through and right
    // turn, and weighs as left_turn_equivalent through vehicles in its lane group (HCM 6th ed.,
    // ch. 31), the opposing flow taken at its rate in its green: hourly / opposing_green_share.
    // 0 counts it as one vehicle (the timing file's plans, whose lane groups Synchro sized).
    double opposing_green_share = 0;
    double left_critical_headway = 4.5, left_follow_up_headway = 2.5;  // s
};

// Through vehicles one permitted left turn is worth in a lane of `saturation_per_lane`,
// against `opposing_flow` veh/h: the lane's saturation flow over the left's permitted saturation
// flow s_p = v_o exp(-v_o t_c / 3600) / (1 - exp(-v_o t_f / 3600)) (HCM 6th ed., ch. 31), at
// least 1; 1 when nothing opposes it. 700 veh/h opposing at 1,800 veh/h: 2.37.
double left_turn_equivalent(double opposing_flow, double saturation_per_lane, double critical_headway,
                            double follow_up_headway);

// The counted flow of one column (bound + turn, e.g. "EBL"), veh/h; 0 where it has none.
double volume_of(const GroupVolumes& volumes, const std::string& column);

// The flow a left turn of `bound` yields to: the through and right turn of the approach facing
// it (EB-WB, NB-SB, NE-SW, NW-SE), veh/h; 0 for a bound without one.
double opposing_flow(const GroupVolumes& volumes, const std::string& bound);

// The critical path of the plan for `volumes` (HCM 6th ed. ch. 19, critical-lane method): per
// barrier the ring whose phases' flow ratios add up to more; `flow_ratio` is the sum Y over the
// barriers, `lost_time` the yellow and all-red of the critical phases (the start-up lost time
// and the extension of effective green, both about 2 s, cancel).
struct CriticalPath {
    double flow_ratio = 0;
    double lost_time = 0;
    std::vector<int> phases;
};
CriticalPath critical_path(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options);

// The shortest cycle the plan's phases allow: per barrier the ring whose minimum greens,
// yellows and all-reds add up to most, summed over the barriers.
double minimum_cycle(const Intersection& in);

// `in` with its MaxGreens re-timed for `volumes`. Returns `in` unchanged, with a note, when
// the counted volumes give no phase any flow, or when the minimum greens and clearances
// already fill the cycle. `notes` gets one line per changed intersection (old -> new greens).
Intersection resplit(const Intersection& in, const GroupVolumes& volumes, const ResplitOptions& options,
                     std::vector<std::string>& notes);

}  // namespace crossroads::signals
