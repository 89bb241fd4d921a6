#include "geh/geh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace crossroads::geh {

double SimulatedCounts::get(const std::string& from_edge, const std::string& to_edge,
                            const counts::Interval& interval) const {
    auto it = counts.find({from_edge, to_edge});
    if (it == counts.end()) return 0;
    auto jt = it->second.find(interval);
    return jt == it->second.end() ? 0 : jt->second;
}

std::string ComparisonRow::label() const {
    return intersection + " " + approach + " " + std::string(1, movement);
}

namespace {
void mean_and_sd(const std::vector<double>& values, double& mean, double& sd) {
    mean = 0;
    sd = 0;
    if (values.empty()) return;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    if (values.size() < 2) return;
    double ss = 0;
    for (double v : values) ss += (v - mean) * (v - mean);
    sd = std::sqrt(ss / static_cast<double>(values.size() - 1));  // sample standard deviation
}
}  // namespace

std::vector<ComparisonRow> compare(const movements::MovementTable& movements, const counts::Table& period,
                                   const std::vector<SimulatedCounts>& simulated) {
    // The counts by movement key, in table order.
    std::map<counts::MovementKey, std::vector<const counts::CountRow*>> counted;
    for (const auto& c : period.rows) counted[c.key()].push_back(&c);
    std::vector<ComparisonRow> rows;
    for (const auto& m : movements.rows) {
        ComparisonRow base;
        base.intersection = m.intersection;
        base.junction = m.junction;
        base.approach = m.approach;
        base.movement = m.movement;
        base.from_edge = m.from_edge;
        base.to_edge = m.to_edge;

        auto found = counted.find(m.key());
        if (found == counted.end()) continue;
        std::vector<const counts::CountRow*> observed = found->second;
        std::sort(observed.begin(), observed.end(), [](auto* a, auto* b) { return a->begin < b->begin; });

        ComparisonRow whole = base;
        whole.whole_period = true;
        whole.begin = observed.front()->begin;
        whole.end = observed.back()->end;
        std::vector<double> whole_per_seed(simulated.size(), 0.0);
        for (const auto* c : observed) {
            ComparisonRow row = base;
            row.begin = c->begin;
            row.end = c->end;
            row.observed = c->count;
            std::vector<double> per_seed;
            for (size_t s = 0; s < simulated.size(); ++s) {
                double v = simulated[s].get(m.from_edge, m.to_edge, {c->begin, c->end});
                per_seed.push_back(v);
                whole_per_seed[s] += v;
            }
            mean_and_sd(per_seed, row.simulated, row.simulated_sd);
            whole.observed += row.observed;
            rows.push_back(row);
        }
        mean_and_sd(whole_per_seed, whole.simulated, whole.simulated_sd);
        rows.push_back(whole);
    }
    return rows;
}

Statistics statistics(const std::vector<ComparisonRow>& rows, const std::string& intersection) {
    Statistics s;
    std::vector<double> x, y;
    double below3 = 0, below5 = 0, below10 = 0, sum_geh = 0;
    double first = std::numeric_limits<double>::infinity(), last = -first;
    for (const auto& r : rows) {
        if (r.whole_period || (!intersection.empty() && r.intersection != intersection)) continue;
        double g = r.geh();
        ++s.movement_intervals;
        below3 += g < 3;
        below5 += g < 5;
        below10 += g < 10;
        sum_geh += g;
        s.max_geh = std::max(s.max_geh, g);
        s.observed_vehicles += r.observed;
        s.simulated_vehicles += r.simulated;
        first = std::min(first, r.begin);
        last = std::max(last, r.end);
        x.push_back(r.observed_hourly());
        y.push_back(r.simulated_hourly());
    }
    if (s.movement_intervals == 0) return s;
    double n = static_cast<double>(s.movement_intervals);
    s.share_geh3 = below3 / n;
    s.share_geh5 = below5 / n;
    s.share_geh10 = below10 / n;
    s.mean_geh = sum_geh / n;
    double hours = (last - first) / 3600.0;
    if (hours > 0) {
        s.total_observed_hourly = s.observed_vehicles / hours;
        s.total_simulated_hourly = s.simulated_vehicles / hours;
        s.total_geh = geh(s.total_simulated_hourly, s.total_observed_hourly);
    }
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxx = 0, sxy = 0, syy = 0, sq = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
        syy += (y[i] - my) * (y[i] - my);
        sq += (y[i] - x[i]) * (y[i] - x[i]);
    }
    s.rmse = std::sqrt(sq / n);
    if (sxx > 0) {
        s.slope = sxy / sxx;
        s.intercept = my - s.slope * mx;
        s.r_squared = syy > 0 ? sxy * sxy / (sxx * syy) : 0.0;  // constant simulated: no fit
    }
    return s;
}

}  // namespace crossroads::geh
