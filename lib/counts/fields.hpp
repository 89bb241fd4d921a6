#pragma once
// Field helpers the count and site readers share: coordinates in degrees, time cells, vehicle
// classes and "did you mean" hints for misspelt names.
#include <optional>
#include <string>
#include <vector>

namespace crossroads::counts {

// A WGS 84 coordinate in degrees, at most `limit` (90 for a latitude, 180 for a longitude) in
// magnitude; otherwise an InputError at file:line, column.
double parse_degrees(const std::string& file, long line, const std::string& column, const std::string& text,
                     double limit);

// A time cell as count exports write it: a time of day ("07:00", "7:00:00", "7:00 AM") or a date
// and time ("2024-05-14 07:00", "2024-05-14T07:00:00", "5/14/2024 7:00:00 PM"). Returns the
// seconds since midnight and the date as written (empty without one); nothing for anything else.
struct Timestamp {
    double seconds = 0;
    std::string date;
};
std::optional<Timestamp> parse_timestamp(const std::string& text);

// What a vehicle-class label names: vehicles to count, a total of the other classes ("Total",
// "All", "App. Total"), or road users that are not motor vehicles (pedestrians, bicycles, bikes,
// cyclists). Only the first are counted: the others would add vehicles twice or add people.
enum class ClassKind { vehicles, total, not_vehicles };
ClassKind class_kind(const std::string& label);

// Levenshtein distance, case-insensitive (for "did you mean" hints).
size_t edit_distance(const std::string& a, const std::string& b);
// The candidate closest to `text` if it is close enough to be a plausible misspelling
// (distance at most max(2, length / 3)), else empty.
std::string closest_name(const std::string& text, const std::vector<std::string>& candidates);

}  // namespace crossroads::counts
