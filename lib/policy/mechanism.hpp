#pragma once
// The conflict-resolution mechanism (paper 3.3, policy-runner.md), applied after the policy:
// 1. an RV that decides Go may enter only if no vehicle is inside the junction on a stream that
//    conflicts with its own;
// 2. among RVs deciding Go on mutually conflicting streams, the stream with the highest priority
//    score (mean of its normalized waiting time and normalized queue length) enters, ties to the
//    lower vehicle id (ZoneVehicle::id_rank); the others Stop. With more than two streams this is
//    greedy: streams in score order, each admitted unless it conflicts with one admitted before;
// 3. a Go turned into Stop is a conflict decision.
// Reading of step 1's "inside on a conflicting stream": a vehicle inside counts until it has
// passed the last point where its path crosses the other stream's internal lanes (plus its length;
// InternalLane::clear_at, JunctionSnapshot::cleared), not for the whole of its chain: the left
// turns of the demo corridor's big junctions are 30-40 m long, and holding the line for a vehicle
// already across the RV's path made go wait more than notl (demo 100% RVs, seeds 42-44:
// 0.09/0.11/0.08 s -> 0.04/0.03/0.06 s; notl 0.13/0.13/0.09 s).
// It applies to entrants: controlled RVs with no vehicle ahead of them on their lane in the zone
// (the ones that can reach the junction next) that are about to enter (about_to_enter); an RV
// behind another vehicle, or still far from the line for its speed, keeps its action and is
// checked once it is at the front and near the line. Reading of "may enter": the check is on
// entering, so an RV 30 m out that could still stop at the line after another second of Go is not
// entering yet. Holding every front RV from the zone's edge whenever a conflicting vehicle was
// anywhere on the long internal lanes of a big junction stopped approaching RVs for vehicles that
// were gone before they arrived. Priority scores come from the truth stats whatever the
// observation source: the mechanism stands for the RVs' negotiation at the entrance, where the
// contenders see each other.
// Reading tried and not taken (blackout at step 100, 50% RVs, 4x demand, 3000 steps, seeds 42-44):
// letting an RV that step 1 holds still contend in step 2, so that a waiting stream with the
// higher priority makes the conflicting RVs Stop until the junction clears for it (the paper's
// "the others must wait"), lowered the zone speed from 1.39/1.59/1.31 to 0.58/0.59/0.68 m/s: the
// HVs of the stream inside do not see the reservation and keep the junction occupied, so both
// streams' RVs end up standing.
#include "policy/controller.hpp"
#include "policy/observation.hpp"

#include <vector>

namespace crossroads::policy {

double priority_score(const StreamStats& stats, int stream);

inline constexpr double kGoAcceleration = 2.6;  // m/s^2, a Go's a_max (paper Table 1)
inline constexpr double kEntryDecel = 4.5;      // m/s^2, comfortable braking (the packs' vType decel)
inline constexpr double kEntryMargin = 1.0;     // m, slack on the braking distance

// True when `v` must be decided now: after one more step of Go (speed + a_max dt) it could no
// longer stop at the line with kEntryDecel, i.e. distance <= v' dt + v'^2 / (2 b) + margin. A
// standing RV is about to enter within 4.4 m of the line, one at 10 m/s within 31 m.
bool about_to_enter(const ZoneVehicle& v, double dt = 1.0);

inline constexpr double kCommitMargin = 0.5;  // m: the runner's Stop halts this far before the line
// True when `v` can no longer stop at the line with kEntryDecel (moving, distance < v^2 / (2 b) +
// margin). Such an RV enters whatever the mechanism says, so the mechanism keeps its Go and treats
// its stream as inside the junction for everyone else: stopping it would only make SUMO brake it
// into the junction with the right of way given back, and let a conflicting RV in beside it.
bool committed(const ZoneVehicle& v);

class Mechanism {
public:
    // Post-processes `actions` (one per snapshot.zone entry) in place and adds to `counts` the
    // conflict decisions it made (decisions themselves are counted by the caller).
    void resolve(const ControlledJunction& junction, const JunctionSnapshot& snapshot, const StreamStats& stats,
                 const std::vector<uint8_t>& controlled, std::vector<Action>& actions, DecisionCounts& counts);

private:
    std::vector<double> m_lane_front;  // smallest distance per incoming lane (reused)
};

}  // namespace crossroads::policy
