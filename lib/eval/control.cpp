#include "eval/control.hpp"

#include <algorithm>

namespace crossroads::eval {

double go_speed(double speed, double lane_speed_limit, double dt) {
    return std::min(speed + kMaxAcceleration * dt, lane_speed_limit);
}

double stop_speed(double speed, double distance, double dt) {
    double d = distance - kStopMargin;
    if (d <= 0) return 0.0;
    double next = std::max(0.0, speed - speed * speed / (2 * d) * dt);
    // Never more than the remaining distance in one step (the formula's discrete form can
    // overshoot at step length 1 s), and creep up when standing.
    double creep = std::min(2.0, d / (2 * dt));
    if (next < creep && speed < 1.0) next = creep;
    return std::min(next, d / dt);
}

}  // namespace crossroads::eval
