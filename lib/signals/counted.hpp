#pragma once
// Signal timing without a timing file: for every counted site whose junction the network
// signalises, a timing plan (the same `Intersection` a UTDF file gives) made from the counted
// flows of the period, so that the programs, the re-split and the stop-bar lanes are built by
// the machinery the timing file uses (programs.hpp, resplit.hpp, lanes.hpp). docs/signals.md
// gives the method with its sources; in short:
//
// - Phases (NEMA dual ring, two barriers): the axis (NB/SB, EB/WB, as movements::classify_site
//   names the approaches) with more counted flow is barrier 1 (phases 1, 2, 5, 6), the other
//   barrier 2 (3, 4, 7, 8). Each approach's through and right turn run in its through phase (2,
//   6, 4, 8); its left runs permitted in the same phase, and also protected in a leading left
//   phase (5, 1, 7, 3: the opposing through's ring) where the left-turn phasing guidance asks
//   for it (left >= kProtectedLeftFlow veh/h, or left x opposing flow above the cross-product
//   threshold for the opposing lanes). A left without opposing traffic runs protected with its
//   through. Right turns may go on red. Each barrier then takes, of the guidance's lefts, dual
//   leading lefts (a permitted left beside the facing protected one) and every opposed left
//   protected, the one with the shortest Webster optimum cycle (dual lefts win a tie, every
//   left only where shorter).
// - Cycle: Webster's optimum C0 = (1.5 L + 5) / (1 - Y) (Webster 1958, Road Research Technical
//   Paper 39), Y the sum of the critical flow ratios (per barrier the ring with the larger sum,
//   resplit.hpp critical_path), L the lost time (yellow + all-red of the critical phases: HCM
//   6th ed. ch. 19, start-up lost time 2 s and extension of effective green 2 s cancel), clamped
//   to [min_cycle, max_cycle]; Y >= max_flow_ratio gives max_cycle (over capacity).
// - Greens: Webster's split, the cycle's green in proportion to the flow ratios, no phase below
//   its minimum green (resplit), then MaxGreen = that green times max_green_factor (the actuated
//   controller gaps out earlier; the nominal cycle is the sum at MaxGreen).
// - Clearances from the approach speed (ITE, Traffic Engineering Handbook): yellow
//   y = t + v / (2 a) (t = 1 s, a = 3.05 m/s^2, level grade), all-red r = (W + l) / v (W the
//   crossing width, l = 6.1 m), clamped to [3, 6] s and [1, 3] s.
// - Lanes (when add_lanes): a left turn of at least kLeftBayFlow veh/h gets a lane of its own,
//   two from kDualLeftFlow; a right turn of at least kRightBayFlow veh/h one. Approaches the
//   warrants change get lane counts (Synchro's [Lanes] layout) for plan_stop_bar_lanes.
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/programs.hpp"
#include "signals/resplit.hpp"
#include "signals/utdf.hpp"

#include <map>
#include <string>
#include <vector>

namespace crossroads::signals {

struct CountedTimingOptions {
    double saturation_per_lane = 1800;       // veh/h of green per lane (HCM base 1900, less for real lanes)
    double min_cycle = 40, max_cycle = 150;  // s
    double max_flow_ratio = 0.95;            // Y at or above: the cycle is max_cycle
    double min_green = 7;                    // s (TSTM: 7-10 s for a through phase)
    // A protected left-turn phase's minimum green (FHWA Traffic Signal Timing Manual 2008, table
    // 5-3: 2-5 s for a left-turn phase): a through phase's 7 s took time from the through traffic
    // for lefts of 50-80 veh/h.
    double min_green_left = 5;       // s
    double vehicle_extension = 1.0;  // s, VehExt (+ BuildOptions::gap_occupancy = max-gap)
    double max_green_factor = 1.25;  // MaxGreen over the Webster green
    // Left-turn phasing (FHWA Traffic Signal Timing Manual 2008, sec. 4.4.1): protected when
    // the left flow reaches this, or left x opposing flow (veh/h)^2 exceeds the cross product
    // for one opposing lane (50,000) or two and more (100,000).
    double protected_left_flow = 240;
    double cross_product_one_lane = 50000, cross_product_more_lanes = 100000;
    // Clearances (ITE): perception-reaction time, deceleration, vehicle length.
    double reaction_time = 1.0, deceleration = 3.05, vehicle_length = 6.1;
    // Turn-lane warrants at signals (veh/h in the peak period; HCM 6th ed. ch. 19 and the usual
    // agency guidance: an exclusive left-turn lane from 100 veh/h, dual lefts from 300 veh/h; an
    // exclusive right-turn lane from 300 veh/h).
    bool add_lanes = true;
    double left_bay_flow = 100, dual_left_flow = 300, right_bay_flow = 300;
    // A permitted left turn's gap acceptance (HCM 6th ed., ch. 31, permitted left-turn
    // saturation flow): critical headway and follow-up headway, s.
    double left_critical_headway = 4.5, left_follow_up_headway = 2.5;
    // The share of the cycle the opposing approach has green while a permitted left waits for
    // its gaps. Its traffic reaches the stop line only then, at its hourly flow over this share
    // (half the cycle: the two phases of a main road and its side street), and that rate is what
    // the left's gap acceptance faces.
    double opposing_green_share = 0.5;
    // Capacity: where Webster's optimum cycle for the map's lanes (and the warrants') exceeds
    // max_cycle, lanes are added one at a time (at most this many per junction), each where it
    // lowers the critical flow ratio most: turns up to dual lanes, throughs one over the map.
    int max_capacity_lanes = 4, max_turn_lanes = 2, max_added_through_lanes = 1;
};

// Through vehicles one permitted left turn is worth in a lane it shares with throughs, against
// `opposing_flow` veh/h: the lane's saturation flow over the left's permitted saturation flow
// s_p = v_o exp(-v_o t_c / 3600) / (1 - exp(-v_o t_f / 3600)) (HCM 6th ed., ch. 31); 1 when
// nothing opposes it. 700 veh/h opposing: 2.37.
double left_turn_equivalent(double opposing_flow, const CountedTimingOptions& options = {});

// ITE yellow change interval for an approach speed (m/s), clamped to [3, 6] s.
double ite_yellow(double speed, const CountedTimingOptions& options = {});
// ITE red clearance for a crossing width (m) at an approach speed (m/s), clamped to [1, 3] s.
double ite_all_red(double width, double speed, const CountedTimingOptions& options = {});

struct WebsterCycle {
    double flow_ratio = 0;  // Y
    double lost_time = 0;   // L, s
    double optimum = 0;     // C0 before clamping (infinite when Y >= 1)
    double cycle = 0;       // clamped
    bool clamped = false;
    bool over_capacity = false;  // Y >= max_flow_ratio
};
WebsterCycle webster_cycle(double flow_ratio, double lost_time, const CountedTimingOptions& options = {});

// A lane added by the warrants.
struct LaneChange {
    std::string approach;
    std::string edge;
    char turn = 'L';
    int lanes_before = 0;  // the turn's own lanes in the map
    int lanes_after = 0;
    double flow = 0;  // veh/h
    std::string reason;
};

struct CountedSite {
    std::string intersection;
    std::string junction;
    Intersection plan;  // the timing (id: timing_id(site))
    WebsterCycle webster;
    double cycle = 0;               // the nominal cycle at MaxGreen
    std::vector<LaneChange> lanes;  // what the warrants add
    std::vector<std::string> notes;
};

struct CountedTiming {
    Timing timing;       // one Intersection per signalised counted site
    Timing lane_timing;  // the same with lane counts only on the approaches the warrants change
    std::vector<CountedSite> sites;
    std::vector<std::string> notes;  // over-capacity cycles, sites left out
};

// Counted flows (veh/h) per site id, keyed as the lane group columns ("NBL").
using SiteVolumes = std::map<std::string, GroupVolumes>;

// The plan of one site from its movements (classify) and counted flows.
CountedSite counted_plan(const net::Network& net, const sites::SiteJunction& site,
                         const std::vector<movements::MappedMovement>& moves, const GroupVolumes& flows,
                         const CountedTimingOptions& options = {});

// Plans for every site whose junction(s) a traffic light controls (the others need none).
CountedTiming timing_from_counts(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                 const SiteVolumes& volumes, const Classifier& classify,
                                 const CountedTimingOptions& options = {});

}  // namespace crossroads::signals
