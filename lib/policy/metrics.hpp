#pragma once
// Metric helpers that need no simulator (policy-runner.md "Metrics"), shared by the runner and
// the tests so that the definitions live in one place.
#include "policy/snapshot.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace crossroads::policy {

inline constexpr double kCongestionSpeed = 1.0;  // mean zone speed below this: congested, m/s

// Standing time per passage: a vehicle's waiting time is the time it stands still (speed < 0.1
// m/s) in the control zone of a controlled junction, summed per passage of that junction.
// Indexed by the runner's slot; a passage ends when the vehicle leaves the zone (finish()).
class PassageWaiting {
public:
    // One step of `dt` seconds for the vehicle in `slot` while it is in the zone.
    void observe(int slot, double speed, double dt);
    // Ends the passage of `slot`: returns its total standing time and resets the slot.
    double finish(int slot);
    double current(int slot) const;

private:
    std::vector<double> m_waiting;
};

// Per-stream and overall averages of finished passages.
class WaitingAverages {
public:
    void add(int stream, double waiting);
    long vehicles(int stream) const { return m_count[std::size_t(stream)]; }
    long vehicles() const;
    double average(int stream) const;  // 0 when no vehicle
    double average() const;

private:
    std::array<double, kStreams> m_sum{};
    std::array<long, kStreams> m_count{};
};

// Mean and (sample) standard deviation, for results over seeds. count 0 gives 0, 0; count 1 a
// spread of 0.
struct Spread {
    long count = 0;
    double mean = 0;
    double stddev = 0;
};
Spread spread(const std::vector<double>& values);

// Vehicles per hour from a count over `seconds`.
double throughput_vph(long vehicles, double seconds);
// Congestion (paper 4.5): the mean speed of the vehicles in the zones is below 1 m/s.
bool congested(double mean_zone_speed);

}  // namespace crossroads::policy
