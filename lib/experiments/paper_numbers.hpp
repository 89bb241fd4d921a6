#pragma once
// The paper's own figures that our tables and plots are set beside (Wang et al. 2024,
// ../shared/paper/wang2024-mixed-traffic-control.md). Only what the text and tables state.
#include <array>
#include <optional>
#include <string>

namespace crossroads::experiments::paper {

// Table 3: reduced average waiting time (%) of the learned policy against TL at 50, 60, 70, 80,
// 90 and 100% RVs, and against NoTL at 100% RVs, at intersections I-IV.
inline constexpr std::array<double, 6> kTable3Rates{0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
struct Table3Row {
    const char* intersection;
    std::array<double, 6> vs_tl;
    double vs_notl;
};
inline constexpr std::array<Table3Row, 4> kTable3{{
    {"I", {-15.04, 0.34, 25.98, 32.60, 40.75, 42.01}, 89.91},
    {"II", {41.78, 48.77, 48.90, 51.84, 53.46, 52.80}, 61.46},
    {"III", {-40.53, -2.83, 2.75, 13.39, 10.60, 22.33}, 66.72},
    {"IV", {-15.91, 8.20, 9.70, 44.47, 52.19, 66.63}, 81.73},
}};

// The value of Table 3 for an intersection label and RV rate (baseline "tl" or "notl").
inline std::optional<double> table3_value(const std::string& intersection, const std::string& baseline, double rate) {
    for (const auto& row : kTable3) {
        if (intersection != row.intersection) continue;
        if (baseline == "notl") return rate == 1.0 ? std::optional<double>(row.vs_notl) : std::nullopt;
        for (size_t i = 0; i < kTable3Rates.size(); ++i)
            if (kTable3Rates[i] == rate) return row.vs_tl[i];
    }
    return std::nullopt;
}

// Figure 13 (intersection I): without lights and RVs congestion forms from 200 v/h; at the real
// demand of about 700 v/h 5% RVs keep it free.
inline constexpr double kNotlOnsetVph = 200;
inline constexpr double kRealDemandVph = 700;
inline constexpr double kFreeRateAtRealDemand = 0.05;

inline constexpr const char* kBlackout =
    "Figures 9-10: without RVs a gridlock forms within 15 min of the blackout (at the 100th step); with 50% RVs "
    "the waiting time stays low and stable.";
inline constexpr const char* kDrop =
    "Figure 11: after a drop from 90% to 50% RVs (at the 100th step) traffic stays stable; NoTL's waiting time "
    "grows exponentially (deadlock).";
inline constexpr const char* kV2V =
    "Figure 21: the estimation error grows with the hops and the PER; with three hops at 20% PER the queue-length "
    "error exceeds 20%.";

}  // namespace crossroads::experiments::paper
