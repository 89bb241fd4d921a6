#include "signals/warrant.hpp"

#include <array>
#include <cmath>

namespace crossroads::signals {

namespace {

struct Headways {
    double critical, follow_up;  // s
};
// HCM 6th ed. ch. 20, base values for a two-lane major street.
constexpr Headways kMajorLeft{4.1, 2.2};
constexpr Headways kMinorRight{6.2, 3.3};
constexpr Headways kMinorThrough{6.5, 4.0};
constexpr Headways kMinorLeft{7.1, 3.5};

double flow(const GroupVolumes& flows, const std::string& bound, char turn) {
    return volume_of(flows, bound + turn);
}

// A bound's left and U-turns: both cross the opposing stream.
double lefts(const GroupVolumes& flows, const std::string& bound) {
    return flow(flows, bound, 'L') + flow(flows, bound, 'U');
}

double total(const GroupVolumes& flows, const std::string& bound) {
    return lefts(flows, bound) + flow(flows, bound, 'T') + flow(flows, bound, 'R');
}

}  // namespace

double potential_capacity(double conflicting, double critical_headway, double follow_up) {
    if (conflicting <= 0) return 3600.0 / follow_up;
    return conflicting * std::exp(-conflicting * critical_headway / 3600.0) /
           (1.0 - std::exp(-conflicting * follow_up / 3600.0));
}

std::optional<StopOverload> stop_control_overload(const GroupVolumes& flows) {
    for (const auto& [column, volume] : flows) {
        const std::string bound = column.substr(0, 2);
        if (volume > 0 && bound != "NB" && bound != "SB" && bound != "EB" && bound != "WB") return std::nullopt;
    }
    const bool east_west_major = total(flows, "EB") + total(flows, "WB") >= total(flows, "NB") + total(flows, "SB");
    // Each major bound with its opposing one; each minor bound with the major bound it merges
    // into on a right turn (right-hand traffic: NB turns right into EB) and the opposing minor.
    const std::array<std::string, 2> major =
        east_west_major ? std::array<std::string, 2>{"EB", "WB"} : std::array<std::string, 2>{"NB", "SB"};
    const std::array<std::string, 2> minor =
        east_west_major ? std::array<std::string, 2>{"NB", "SB"} : std::array<std::string, 2>{"WB", "EB"};
    // NB merges into EB, SB into WB; WB into NB, EB into SB (the minor order above matches).
    const double crossing = 2 * (lefts(flows, major[0]) + lefts(flows, major[1])) + flow(flows, major[0], 'T') +
                            flow(flows, major[1], 'T') +
                            0.5 * (flow(flows, major[0], 'R') + flow(flows, major[1], 'R'));
    std::optional<StopOverload> worst;
    auto check = [&](const std::string& column, double volume, double conflicting, Headways h) {
        if (volume <= 0) return;
        double capacity = potential_capacity(conflicting, h.critical, h.follow_up);
        if (volume <= capacity) return;
        if (!worst || volume / capacity > worst->volume / worst->capacity)
            worst = StopOverload{column, volume, conflicting, capacity};
    };
    for (int k = 0; k < 2; ++k) {
        const std::string& own = major[static_cast<size_t>(k)];
        const std::string& opposing = major[static_cast<size_t>(1 - k)];
        check(own + "L", lefts(flows, own), flow(flows, opposing, 'T') + flow(flows, opposing, 'R'), kMajorLeft);
    }
    for (int k = 0; k < 2; ++k) {
        const std::string& own = minor[static_cast<size_t>(k)];
        const std::string& opposing = minor[static_cast<size_t>(1 - k)];
        const std::string& merged = major[static_cast<size_t>(k)];
        check(own + "R", flow(flows, own, 'R'), flow(flows, merged, 'T') + 0.5 * flow(flows, merged, 'R'), kMinorRight);
        check(own + "T", flow(flows, own, 'T'), crossing, kMinorThrough);
        check(own + "L", lefts(flows, own), crossing + 0.5 * (flow(flows, opposing, 'T') + flow(flows, opposing, 'R')),
              kMinorLeft);
    }
    return worst;
}

}  // namespace crossroads::signals
