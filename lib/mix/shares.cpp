#include "mix/shares.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <numeric>
#include <random>

namespace crossroads::mix {

std::vector<long> rv_counts(const std::vector<long>& sizes, int percent, const std::vector<std::uint64_t>& tie_rank) {
    if (percent < 0 || percent > 100) throw Error("rv_counts: percent out of range");
    if (tie_rank.size() != sizes.size()) throw Error("rv_counts: one tie rank per group needed");
    std::vector<long> counts(sizes.size());
    std::vector<long> remainder(sizes.size());
    long total = 0;
    long floors = 0;
    for (std::size_t g = 0; g < sizes.size(); ++g) {
        long quota100 = static_cast<long>(percent) * sizes[g];  // quota in hundredths of a vehicle
        counts[g] = quota100 / 100;
        remainder[g] = quota100 % 100;
        total += sizes[g];
        floors += counts[g];
    }
    long target = (static_cast<long>(percent) * total + 50) / 100;
    long extra = target - floors;  // < number of groups with a remainder, so one each at most
    std::vector<std::size_t> order(sizes.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (remainder[a] != remainder[b]) return remainder[a] > remainder[b];
        return tie_rank[a] < tie_rank[b];
    });
    for (std::size_t i = 0; i < order.size() && extra > 0; ++i) {
        if (remainder[order[i]] == 0) break;
        ++counts[order[i]];
        --extra;
    }
    if (extra != 0) throw Error("rv_counts: largest remainder did not reach the total");
    return counts;
}

std::vector<bool> choose_rvs(const std::vector<std::size_t>& group_of, std::size_t groups, int percent,
                             std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    std::vector<std::uint64_t> vehicle_rank(group_of.size());
    for (auto& r : vehicle_rank) r = engine();
    std::vector<std::uint64_t> group_rank(groups);
    for (auto& r : group_rank) r = engine();

    std::vector<std::vector<std::size_t>> members(groups);
    for (std::size_t i = 0; i < group_of.size(); ++i) {
        if (group_of[i] >= groups) throw Error("choose_rvs: group index out of range");
        members[group_of[i]].push_back(i);
    }
    std::vector<long> sizes(groups);
    for (std::size_t g = 0; g < groups; ++g) sizes[g] = static_cast<long>(members[g].size());
    auto counts = rv_counts(sizes, percent, group_rank);

    std::vector<bool> is_rv(group_of.size(), false);
    for (std::size_t g = 0; g < groups; ++g) {
        auto& m = members[g];
        std::sort(m.begin(), m.end(), [&](std::size_t a, std::size_t b) {
            return vehicle_rank[a] != vehicle_rank[b] ? vehicle_rank[a] < vehicle_rank[b] : a < b;
        });
        for (long k = 0; k < counts[g]; ++k) is_rv[m[static_cast<std::size_t>(k)]] = true;
    }
    return is_rv;
}

}  // namespace crossroads::mix
