#pragma once
// The low-level command of a controlled RV (paper 3.2.1, policy-runner.md "Control zone and
// actions"), as the speed to command for the next step. SUMO's own safety checks stay on (the
// default speed mode), so a commanded speed that would cause a collision is overridden.
namespace crossroads::eval {

inline constexpr double kMaxAcceleration = 2.6;  // m/s^2, paper Table 1
inline constexpr double kStopMargin = 0.5;       // m before the stop line counts as "at the line"

// SUMO speed modes (TraCI setSpeedMode bits: 1 safe speed, 2 max accel, 4 max decel, 8 right of
// way at junctions, 16 brake hard for a red light). A Go RV runs with 23, everything but the right
// of way: the mechanism, not SUMO's priority rules, decides who enters, and an RV admitted from a
// minor road must not wait for major-road RVs the mechanism holds (measured on
// tests/eval/packs/cross, 100% RVs: go 45.0 s of waiting with 31 everywhere, 0.51 s with 23 on
// Go; notl 4.07 s). Car-following safety stays on. Stop, HVs and RVs that have crossed use 31.
inline constexpr int kDefaultSpeedMode = 31;
inline constexpr int kGoSpeedMode = 23;

// Go: accelerate at a_max, up to the lane's speed limit.
double go_speed(double speed, double lane_speed_limit, double dt = 1.0);
// Stop: decelerate with a = -v^2 / (2 d), d the distance to the stop line, so that the RV halts
// at the line. An RV already standing short of the line (behind a vehicle that has since gone)
// creeps up to it at a speed that covers at most half the remaining distance per step: the
// paper's formula alone (a = 0 at v = 0) would leave it standing wherever it first halted.
// The creep halves the remaining distance each step, so a held RV's commanded speed only tends to
// 0 and SUMO keeps registering its approach at the junction for some steps (HVs on minor links
// and inside the junction go on yielding to it). Both alternatives measured worse or no better
// on the blackout runs with 50% RVs (blackout at step 100, 4x demand, 3000 steps, seeds 42-44:
// now 1.39/1.59/1.31 m/s): an exact halt 1 m before the line (the approach withdrawn at once,
// minor HVs flood in) 1.21 against 1.71 m/s on seed 42 over 1000 steps, and 1.25/1.36/0.84
// against 1.14/0.96/1.10 at 4.5x; a request kept while held (HVs waiting inside for it never
// leave) 0.56/0.65/0.53.
double stop_speed(double speed, double distance, double dt = 1.0);

}  // namespace crossroads::eval
