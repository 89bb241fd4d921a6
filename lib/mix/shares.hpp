#pragma once
// Exact robot-vehicle shares. The paper draws each vehicle's type at random, so a nominal 30%
// came out as 28.5% in one SUMO run (sumo-notes.md); here the number of RVs is fixed per route
// and interval, and only which vehicles they are is left to the seed.
#include <cstdint>
#include <vector>

namespace crossroads::mix {

// RVs per group for a rate of `percent` (0..100) of groups of `sizes` vehicles: every group gets
// floor(percent * size / 100), and the groups with the largest remainders one more each, until
// the total is percent * (sum of sizes) / 100 rounded half up. So the total is exact and each
// group is within one vehicle of its own quota. Ties between equal remainders are broken by
// `tie_rank` (lower first; one entry per group), which the caller draws from the seed so that
// no route or interval is favoured by its position. Integer arithmetic: no rounding drift.
std::vector<long> rv_counts(const std::vector<long>& sizes, int percent, const std::vector<std::uint64_t>& tie_rank);

// Which vehicles are RVs: `group_of[i]` is the group (0..groups-1) of vehicle i. Each vehicle
// and each group gets a rank drawn from std::mt19937_64(seed) (its output is fixed by the C++
// standard, so the choice is the same on every platform); the rv_counts() lowest-ranked
// vehicles of each group are RVs.
std::vector<bool> choose_rvs(const std::vector<std::size_t>& group_of, std::size_t groups, int percent,
                             std::uint64_t seed);

}  // namespace crossroads::mix
