#pragma once
// The boundary between the policy logic (lib/policy, no simulator) and the runner (lib/eval,
// libsumo): what the runner reads from the simulation every step for one controlled junction.
// The runner owns one JunctionSnapshot per controlled junction and refills it in place every step
// (clear() keeps the capacity), so no step allocates once the vectors have grown.
#include <array>
#include <cstdint>
#include <vector>

namespace crossroads::policy {

enum class Action : uint8_t { stop, go };

// Streams: leg x turn. Legs are the compass side a vehicle arrives from (a northbound vehicle
// arrives on the S leg, as the paper's "S-C"); turns C (crossing), L (left, incl. U-turn), R.
// Stream index = leg * 3 + turn, so 0 = N-C, 1 = N-L, 2 = N-R, 3 = E-C, ..., 11 = W-R.
enum class LegId : uint8_t { N = 0, E = 1, S = 2, W = 3 };
enum class TurnId : uint8_t { C = 0, L = 1, R = 2 };
inline constexpr int kLegs = 4;
inline constexpr int kStreams = 12;
inline constexpr int kSegments = 10;  // occupancy map cells per stream (paper 3.2.2)
constexpr int stream_index(int leg, int turn) {
    return leg * 3 + turn;
}
constexpr int stream_leg(int stream) {
    return stream / 3;
}
constexpr int stream_turn(int stream) {
    return stream % 3;
}

// A vehicle on an incoming lane of the junction within the control zone (default 30 m of the
// stop line), with a movement through the junction (its next edge is an outgoing edge).
struct ZoneVehicle {
    int slot = -1;        // the runner's own index of the vehicle (stable while it is in the zone);
                          // actions are returned per zone entry, the slot lets the runner map back
    long id_rank = 0;     // orders vehicles as "the lower vehicle id" for ties (paper 3.3): the
                          // runner gives the order in which it first saw the vehicle (depart order)
    int stream = -1;      // 0..11, ControlledJunction::stream_of(lane, next edge)
    int lane = -1;        // index into ControlledJunction::lanes() (ControlledJunction::lane_index)
    bool is_rv = false;   // vType "rv"
    double distance = 0;  // to the stop line (lane length - lane position), m
    double speed = 0;     // m/s
    double waiting = 0;   // accumulated standing time (speed < 0.1 m/s) in this zone, s
};

struct JunctionSnapshot {
    // Vehicles in the zone, any order (the policy code sorts its own index copy when needed).
    std::vector<ZoneVehicle> zone;
    // Inner lane segments occupied per stream (1 where a vehicle is, else 0). Fill with
    // ControlledJunction::occupy(snapshot, internal lane index, position on that lane).
    std::array<std::array<uint8_t, kSegments>, kStreams> occupancy{};
    // Some vehicle (any) is inside the junction on stream j (set by occupy() as well).
    std::array<bool, kStreams> inside{};
    // Bit s of cleared[j]: every vehicle inside on stream j has passed all its conflict points
    // with stream s (ControlledJunction::occupy; 0, the default, means it still blocks every
    // conflicting stream).
    std::array<uint16_t, kStreams> cleared{};
    double time = 0;  // simulation time, s

    // Empties the snapshot for the next step without giving memory back.
    void clear() {
        zone.clear();
        for (auto& row : occupancy) row.fill(0);
        inside.fill(false);
        cleared.fill(0);
    }
};

}  // namespace crossroads::policy
