#include "policy/observation.hpp"

#include <algorithm>
#include <cmath>

namespace crossroads::policy {

namespace {
double clip01(double v) {
    return std::clamp(v, 0.0, 1.0);
}
double capacity(double zone) {
    return zone > 0 ? zone / kVehicleSpacing : 1.0;
}
}  // namespace

std::array<int, kObservedStreams> observation_streams(int ego_leg) {
    std::array<int, kObservedStreams> out{};
    for (int k = 0; k < kLegs; ++k) {
        int leg = (ego_leg + k) % kLegs;  // N=0, E=1, S=2, W=3 is clockwise on the compass
        out[size_t(2 * k)] = stream_index(leg, static_cast<int>(TurnId::C));
        out[size_t(2 * k + 1)] = stream_index(leg, static_cast<int>(TurnId::L));
    }
    return out;
}

void truth_stats(const JunctionSnapshot& snapshot, double zone, StreamStats& out) {
    std::array<double, kStreams> last_rv;
    last_rv.fill(-1);
    std::array<double, kStreams> wait_sum{};
    std::array<int, kStreams> rvs{};
    for (const auto& v : snapshot.zone) {
        if (v.stream < 0 || v.stream >= kStreams || !v.is_rv || v.distance > zone) continue;
        auto s = size_t(v.stream);
        last_rv[s] = std::max(last_rv[s], v.distance);
        wait_sum[s] += v.waiting;
        ++rvs[s];
    }
    std::array<int, kStreams> ahead{};
    for (const auto& v : snapshot.zone) {
        if (v.stream < 0 || v.stream >= kStreams || v.distance > zone) continue;
        auto s = size_t(v.stream);
        if (last_rv[s] >= 0 && v.distance < last_rv[s]) ++ahead[s];
    }
    for (size_t s = 0; s < size_t(kStreams); ++s) {
        out.queue[s] = clip01(ahead[s] / capacity(zone));
        out.waiting[s] = rvs[s] > 0 ? clip01(wait_sum[s] / rvs[s] / kMaxWaiting) : 0.0;
    }
}

void standing_queue(const JunctionSnapshot& snapshot, double zone, std::array<double, kStreams>& out) {
    // Quadratic in the zone's vehicles (tens), so that a step allocates nothing.
    auto standing = [&](const ZoneVehicle& v) {
        return v.stream >= 0 && v.stream < kStreams && v.distance <= zone && v.speed < kStandingSpeed;
    };
    std::array<int, kStreams> longest{};
    const auto& zv = snapshot.zone;
    for (size_t i = 0; i < zv.size(); ++i) {
        if (!standing(zv[i])) continue;
        int ahead = 0;
        bool farthest = true;  // of the standing vehicles on its lane (the first such one on ties)
        for (size_t k = 0; k < zv.size() && farthest; ++k) {
            if (k == i || zv[k].stream != zv[i].stream || zv[k].lane != zv[i].lane) continue;
            if (zv[k].distance < zv[i].distance)
                ++ahead;
            else if (standing(zv[k]) && (zv[k].distance > zv[i].distance || k < i))
                farthest = false;
        }
        if (farthest) longest[size_t(zv[i].stream)] = std::max(longest[size_t(zv[i].stream)], ahead);
    }
    for (size_t s = 0; s < size_t(kStreams); ++s) out[s] = clip01(longest[s] / capacity(zone));
}

void EstimationError::add(const StreamStats& truth, const StreamStats& estimate) {
    for (size_t s = 0; s < size_t(kStreams); ++s) {
        if (truth.queue[s] > 0) {
            queue_sum += std::fabs(truth.queue[s] - estimate.queue[s]) / truth.queue[s];
            ++queue_count;
        }
        if (truth.waiting[s] > 0) {
            waiting_sum += std::fabs(truth.waiting[s] - estimate.waiting[s]) / truth.waiting[s];
            ++waiting_count;
        }
    }
}

EstimationError& EstimationError::operator+=(const EstimationError& o) {
    queue_sum += o.queue_sum;
    queue_count += o.queue_count;
    waiting_sum += o.waiting_sum;
    waiting_count += o.waiting_count;
    return *this;
}

void build_observation(const JunctionSnapshot& snapshot, const StreamStats& stats, int ego_leg, double ego_distance,
                       double zone, float* out) {
    auto order = observation_streams(ego_leg);
    for (int k = 0; k < kObservedStreams; ++k) {
        auto s = size_t(order[size_t(k)]);
        out[2 * k] = float(stats.queue[s]);
        out[2 * k + 1] = float(stats.waiting[s]);
        for (int g = 0; g < kSegments; ++g)
            out[2 * kObservedStreams + kSegments * k + g] = float(snapshot.occupancy[s][size_t(g)]);
    }
    out[kObservationSize - 1] = float(zone > 0 ? clip01(ego_distance / zone) : 0.0);
}

V2VEstimator::V2VEstimator(bool short_range, double per, uint64_t seed)
    : m_short(short_range), m_per(std::clamp(per, 0.0, 1.0)), m_rng(seed) {}

double V2VEstimator::delivery_probability(int hops) const {
    if (hops < 0) return 0.0;
    return std::pow(1.0 - m_per, hops);
}

void V2VEstimator::find_leads(const JunctionSnapshot& snapshot, std::array<int, kStreams>& leads) {
    leads.fill(-1);
    for (size_t i = 0; i < snapshot.zone.size(); ++i) {
        const auto& v = snapshot.zone[i];
        if (!v.is_rv || v.stream < 0 || v.stream >= kStreams) continue;
        int& lead = leads[size_t(v.stream)];
        if (lead < 0 || v.distance < snapshot.zone[size_t(lead)].distance) lead = int(i);
    }
}

int V2VEstimator::hops(const ControlledJunction& junction, const JunctionSnapshot& snapshot,
                       const std::array<int, kStreams>& leads, int sender, int receiver) const {
    if (sender == receiver) return 0;
    auto pos = [&](int i) {
        const auto& v = snapshot.zone[size_t(i)];
        if (v.lane < 0 || v.lane >= int(junction.lanes().size())) return net::Point{};
        return junction.lanes()[size_t(v.lane)].point_at(v.distance);
    };
    auto dist = [&](int a, int b) {
        net::Point p = pos(a), q = pos(b);
        return std::hypot(p.x - q.x, p.y - q.y);
    };
    if (!m_short) return dist(sender, receiver) <= kLongRange ? 1 : -1;
    if (dist(sender, receiver) <= kShortHop) return 1;
    // Relay through the cluster heads: sender -> its stream's lead -> receiver's stream's lead -> receiver.
    int path[4] = {sender, -1, -1, receiver};
    int n = 1;
    int sl = leads[size_t(snapshot.zone[size_t(sender)].stream)];
    int rl = leads[size_t(snapshot.zone[size_t(receiver)].stream)];
    int nodes[4] = {sender, sl, rl, receiver};
    for (int k = 1; k < 4; ++k) {
        if (nodes[k] < 0 || nodes[k] == path[n - 1]) continue;
        path[n++] = nodes[k];
    }
    int hop_count = n - 1;
    if (hop_count > kMaxHops) return -1;
    for (int k = 0; k + 1 < n; ++k)
        if (dist(path[k], path[k + 1]) > kShortHop) return -1;
    return hop_count;
}

void V2VEstimator::estimate(const ControlledJunction& junction, const JunctionSnapshot& snapshot,
                            const std::array<int, kStreams>& leads, int receiver, double zone, StreamStats& out) {
    std::array<double, kStreams> max_queue{};
    std::array<double, kStreams> wait_sum{};
    std::array<int, kStreams> received{};
    for (size_t i = 0; i < snapshot.zone.size(); ++i) {
        const auto& v = snapshot.zone[i];
        if (!v.is_rv || v.speed >= kStandingSpeed || v.distance > zone || v.stream < 0 || v.stream >= kStreams)
            continue;
        int h = hops(junction, snapshot, leads, int(i), receiver);
        if (h < 0) continue;
        if (h > 0 && m_uniform(m_rng) >= delivery_probability(h)) continue;
        auto s = size_t(v.stream);
        max_queue[s] = std::max(max_queue[s], v.distance / kVehicleSpacing);
        wait_sum[s] += v.waiting;
        ++received[s];
    }
    for (size_t s = 0; s < size_t(kStreams); ++s) {
        out.queue[s] = clip01(max_queue[s] / capacity(zone));
        out.waiting[s] = received[s] > 0 ? clip01(wait_sum[s] / received[s] / kMaxWaiting) : 0.0;
    }
}

}  // namespace crossroads::policy
