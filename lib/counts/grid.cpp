#include "counts/grid.hpp"

#include "core/errors.hpp"
#include "core/quote.hpp"
#include "core/text.hpp"

#include <cmath>
#include <tuple>

namespace crossroads::counts {

namespace {

// Whole milliseconds, so that lengths divide exactly (times may have fractional seconds).
using Ms = long long;
Ms ms(double seconds) {
    return std::llround(seconds * 1000.0);
}
Ms floor_div(Ms a, Ms b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

std::string length_name(Ms length) {
    if (length % 60000 == 0) return std::to_string(length / 60000) + "-minute";
    return std::to_string(length / 1000) + (length % 1000 ? "." + std::to_string(length % 1000) : "") + "-second";
}

std::string duration(Ms length) {
    std::string name = length_name(length);
    return name.substr(0, name.find('-')) + " " + name.substr(name.find('-') + 1) + "s";
}

std::string span(const Interval& i) {
    return format_time_of_day(i.begin) + "-" + format_time_of_day(i.end);
}

// The longest interval of all sites: the grid every other one must fit.
struct Reference {
    std::string site;
    Interval interval;
    long line = 0;
    Ms length = 0;
    Ms offset = 0;  // where its steps start, modulo the length
};

Reference longest(const SiteIntervals& intervals) {
    Reference ref;
    for (const auto& [site, list] : intervals)
        for (const auto& [interval, line] : list) {
            Ms length = ms(interval.end - interval.begin);
            if (length > ref.length) ref = {site, interval, line, length, 0};
        }
    ref.offset = ((ms(ref.interval.begin) % ref.length) + ref.length) % ref.length;
    return ref;
}

std::string where(const Reference& ref) {
    return "intersection " + quoted_value(ref.site) + " (" + span(ref.interval) + ", line " + std::to_string(ref.line) +
           ")";
}

// The step of the grid an interval lies in; throws where it is no whole fraction of the step or
// crosses a step's end.
Ms step_of(const Reference& ref, const std::string& site, const Interval& interval, long line, const std::string& file,
           const std::string& column) {
    Ms length = ms(interval.end - interval.begin);
    if (ref.length % length != 0)
        throw InputError(file, line, column,
                         "intersection " + quoted_value(site) + " is counted in " + length_name(length) +
                             " intervals (" + span(interval) + ") and " + where(ref) + " in " +
                             length_name(ref.length) +
                             " ones: the longer is no whole number of the shorter, so there is no common interval to "
                             "sum them to; export every site with the same interval length");
    Ms step = floor_div(ms(interval.begin) - ref.offset, ref.length);
    if (floor_div(ms(interval.end) - ref.offset - 1, ref.length) != step)
        throw InputError(file, line, column,
                         "intersection " + quoted_value(site) + ": interval " + span(interval) +
                             " does not line up with the " + length_name(ref.length) + " intervals of " + where(ref) +
                             "; the intervals of every site must start on one grid (shifted clocks?)");
    return step;
}

}  // namespace

std::vector<CountRow> to_common_grid(std::vector<CountRow> rows, const SiteIntervals& intervals,
                                     const std::string& file, const std::string& column,
                                     std::vector<std::string>& warnings,
                                     const std::map<std::string, std::string>& site_files) {
    auto file_of = [&](const std::string& site) -> const std::string& {
        auto it = site_files.find(site);
        return it == site_files.end() ? file : it->second;
    };
    if (intervals.empty()) return rows;
    Reference ref = longest(intervals);
    // Checks every interval; counts per site how much of each step it covers.
    std::map<std::string, std::map<Ms, Ms>> covered;
    std::map<std::string, size_t> short_intervals;
    for (const auto& [site, list] : intervals)
        for (const auto& [interval, line] : list) {
            Ms step = step_of(ref, site, interval, line, file_of(site), column);
            Ms length = ms(interval.end - interval.begin);
            covered[site][step] += length;
            if (length < ref.length) ++short_intervals[site];
        }
    if (short_intervals.empty()) return rows;  // one grid already: nothing is summed

    auto step_interval = [&](Ms step) {
        double begin = static_cast<double>(ref.offset + step * ref.length) / 1000.0;
        return Interval{begin, begin + static_cast<double>(ref.length) / 1000.0};
    };
    std::map<std::tuple<std::string, Ms, std::string, char>, CountRow> summed;
    for (const auto& r : rows) {
        Ms step = floor_div(ms(r.begin) - ref.offset, ref.length);
        if (covered[r.intersection][step] < ref.length) continue;  // partly counted: left out below
        Interval i = step_interval(step);
        auto [it, inserted] =
            summed.try_emplace({r.intersection, step, r.approach, r.movement},
                               CountRow{r.intersection, r.approach, r.movement, i.begin, i.end, 0, r.line});
        it->second.count += r.count;
        it->second.line = std::min(it->second.line, r.line);
    }
    for (const auto& [site, n] : short_intervals) {
        size_t steps = 0;
        for (const auto& [step, length] : covered[site]) {
            if (length >= ref.length) {
                ++steps;
                continue;
            }
            warnings.push_back("intersection " + quoted_value(site) + ": the " + length_name(ref.length) +
                               " interval " + span(step_interval(step)) + " is counted for only " + duration(length) +
                               " of it; left out (the other sites are summed to " + length_name(ref.length) +
                               " intervals)");
        }
        warnings.push_back("intersection " + quoted_value(site) + ": its " + std::to_string(n) +
                           " shorter intervals are summed to the " + length_name(ref.length) + " intervals of " +
                           where(ref) + " (" + std::to_string(steps) + " intervals after summing)");
    }
    std::vector<CountRow> out;
    out.reserve(summed.size());
    for (auto& [key, row] : summed) out.push_back(row);
    return out;
}

}  // namespace crossroads::counts
