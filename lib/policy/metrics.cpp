#include "policy/metrics.hpp"

#include "policy/observation.hpp"

#include <cmath>

namespace crossroads::policy {

void PassageWaiting::observe(int slot, double speed, double dt) {
    if (slot < 0) return;
    if (size_t(slot) >= m_waiting.size()) m_waiting.resize(size_t(slot) + 1, 0.0);
    if (speed < kStandingSpeed) m_waiting[size_t(slot)] += dt;
}

double PassageWaiting::finish(int slot) {
    if (slot < 0 || size_t(slot) >= m_waiting.size()) return 0.0;
    double w = m_waiting[size_t(slot)];
    m_waiting[size_t(slot)] = 0.0;
    return w;
}

double PassageWaiting::current(int slot) const {
    return slot >= 0 && size_t(slot) < m_waiting.size() ? m_waiting[size_t(slot)] : 0.0;
}

void WaitingAverages::add(int stream, double waiting) {
    if (stream < 0 || stream >= kStreams) return;
    m_sum[size_t(stream)] += waiting;
    ++m_count[size_t(stream)];
}

long WaitingAverages::vehicles() const {
    long n = 0;
    for (long c : m_count) n += c;
    return n;
}

double WaitingAverages::average(int stream) const {
    auto s = size_t(stream);
    return m_count[s] > 0 ? m_sum[s] / double(m_count[s]) : 0.0;
}

double WaitingAverages::average() const {
    double sum = 0;
    for (double v : m_sum) sum += v;
    long n = vehicles();
    return n > 0 ? sum / double(n) : 0.0;
}

Spread spread(const std::vector<double>& values) {
    Spread out;
    out.count = long(values.size());
    if (values.empty()) return out;
    double sum = 0;
    for (double v : values) sum += v;
    out.mean = sum / double(values.size());
    if (values.size() > 1) {
        double sq = 0;
        for (double v : values) sq += (v - out.mean) * (v - out.mean);
        out.stddev = std::sqrt(sq / double(values.size() - 1));
    }
    return out;
}

double throughput_vph(long vehicles, double seconds) {
    return seconds > 0 ? double(vehicles) * 3600.0 / seconds : 0.0;
}

bool congested(double mean_zone_speed) {
    return mean_zone_speed < kCongestionSpeed;
}

}  // namespace crossroads::policy
