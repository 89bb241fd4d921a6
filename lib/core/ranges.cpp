#include "core/ranges.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"

#include <cmath>
#include <cstdio>

namespace crossroads {

namespace {
std::string number(double value) {
    return format_significant(value, 10);
}
}  // namespace

void check_range(std::string_view option, double value, double lowest, double highest) {
    if (std::isfinite(value) && value >= lowest && value <= highest) return;
    throw UsageError(std::string(option) + ": expected a number from " + number(lowest) + " to " + number(highest) +
                     ", got " + number(value));
}

void check_range(std::string_view option, long long value, long long lowest, long long highest) {
    if (value >= lowest && value <= highest) return;
    throw UsageError(std::string(option) + ": expected a whole number from " + std::to_string(lowest) + " to " +
                     std::to_string(highest) + ", got " + std::to_string(value));
}

}  // namespace crossroads
