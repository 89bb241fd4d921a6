#pragma once
// The documented range of every numeric option (docs/option-ranges.md), checked where a command
// validates its configuration, with one message form: "--demand-scale: expected a number from
// 0.01 to 10, got 1e+06". One place, so that no option is left unbounded and no message prints
// a type's own limits (CLI11's 300-digit range of a double).
#include <string>
#include <string_view>

namespace crossroads {

// Throws UsageError naming `option` unless lowest <= value <= highest (and value is finite).
void check_range(std::string_view option, double value, double lowest, double highest);
// The same for whole numbers ("expected a whole number from 1 to 1000, got 0").
void check_range(std::string_view option, long long value, long long lowest, long long highest);

// SUMO's seeds are C ints: every --seed is a whole number in [0, kMaxSeed].
inline constexpr long long kMaxSeed = 2147483647;

}  // namespace crossroads
