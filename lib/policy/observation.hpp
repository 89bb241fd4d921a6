#pragma once
// The RV's observation (paper 3.2.2, policy-runner.md): 97 values
//   [l_1, w_1, ..., l_8, w_8, m_1[0..9], ..., m_8[0..9], d]
// for the 8 streams C and L of every leg, ordered relative to the ego's own leg (its leg first,
// then the others clockwise N -> E -> S -> W; within a leg C then L), so one policy serves every
// orientation. Layout name "wang2024-97" (the name mlp weight files must declare).
#include "policy/snapshot.hpp"
#include "policy/streams.hpp"

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace crossroads::policy {

inline constexpr int kObservedStreams = 8;
inline constexpr int kObservationSize = 2 * kObservedStreams + kSegments * kObservedStreams + 1;  // 97
inline constexpr const char* kObservationLayout = "wang2024-97";
inline constexpr double kVehicleSpacing = 5.0;  // v_len: vehicle length plus gap (paper 3.2.3), m
inline constexpr double kMaxWaiting = 200.0;    // w_max (paper 3.2.4), s
inline constexpr double kStandingSpeed = 0.1;   // below this a vehicle stands (waiting), m/s

// The streams of observation slots 0..7 for an ego arriving on `ego_leg`.
std::array<int, kObservedStreams> observation_streams(int ego_leg);

// Queue length and waiting time per stream, both normalized to [0, 1] (queue by the zone's
// capacity zone / 5 m, waiting by w_max).
struct StreamStats {
    std::array<double, kStreams> queue{};
    std::array<double, kStreams> waiting{};
};

// The simulator's own state: l_j = vehicles ahead of the last RV in the zone on stream j,
// w_j = mean waiting time of the RVs in the zone on j.
void truth_stats(const JunctionSnapshot& snapshot, double zone, StreamStats& out);

// The ground truth of what the V2V queue estimate estimates: a stopped RV's own estimate
// d_i / 5 m counts the vehicles ahead of it in its lane, so per stream this is the longest lane
// queue: on each lane, the vehicles (RVs and HVs) ahead of its farthest standing vehicle (speed
// below kStandingSpeed) in the zone; 0 where nobody stands. Normalized like l_j. It is not l_j of
// truth_stats, which counts the vehicles ahead of the last RV over all the stream's lanes,
// moving or not: on a stream that flows l_j is positive while no stopped RV exists to report.
void standing_queue(const JunctionSnapshot& snapshot, double zone, std::array<double, kStreams>& out);

// The relative error of a V2V estimate against the ground truth (paper 4.10, Figure 21):
// |truth - estimate| / truth over the streams whose truth is above zero (where it is zero the
// relative error is undefined), summed so that the runner can average over receivers, junctions
// and steps. The truth is standing_queue for the queue and truth_stats' w_j for the waiting.
struct EstimationError {
    double queue_sum = 0;  // sum of relative errors of l_j
    long queue_count = 0;
    double waiting_sum = 0;  // sum of relative errors of w_j
    long waiting_count = 0;
    void add(const StreamStats& truth, const StreamStats& estimate);
    EstimationError& operator+=(const EstimationError& o);
};

// Writes the 97 values for the ego `snapshot.zone[ego]` into out[0..96]. `stats` is the truth or
// the ego's V2V estimate; occupancy (local perception) and d always come from the snapshot.
void build_observation(const JunctionSnapshot& snapshot, const StreamStats& stats, int ego_leg, double ego_distance,
                       double zone, float* out);

// The V2V estimate (paper 3.2.3, 4.10): only stopped RVs in the zone broadcast their position,
// own waiting time and own queue estimate d_i / 5 m; a message reaches the receiver with
// probability (1 - PER)^hops. long_range: one hop within 150 m. short_range: up to three hops of
// at most 50 m: direct, else sender -> lead RV of the sender's stream -> lead RV of the
// receiver's stream -> receiver (the lead RV of a stream is its RV nearest the stop line).
// Aggregation per stream: l = the largest received d_i / 5 m, w = the mean received waiting time.
// The receiver always knows its own message.
class V2VEstimator {
public:
    static constexpr double kLongRange = 150.0;
    static constexpr double kShortHop = 50.0;
    static constexpr int kMaxHops = 3;

    V2VEstimator(bool short_range, double per, uint64_t seed);
    // Hops a message needs from zone[sender] to zone[receiver] (0 for itself), or -1 when it
    // cannot arrive. `leads` is the lead RV's zone index per stream (-1 where none).
    int hops(const ControlledJunction& junction, const JunctionSnapshot& snapshot,
             const std::array<int, kStreams>& leads, int sender, int receiver) const;
    // Lead RV per stream (the RV with the smallest distance), for hops().
    static void find_leads(const JunctionSnapshot& snapshot, std::array<int, kStreams>& leads);
    // The estimate seen by zone[receiver]; draws one delivery per (sender, receiver) pair.
    void estimate(const ControlledJunction& junction, const JunctionSnapshot& snapshot,
                  const std::array<int, kStreams>& leads, int receiver, double zone, StreamStats& out);
    double delivery_probability(int hops) const;

private:
    bool m_short;
    double m_per;
    std::mt19937_64 m_rng;
    std::uniform_real_distribution<double> m_uniform{0.0, 1.0};
};

}  // namespace crossroads::policy
