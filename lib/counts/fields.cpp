#include "counts/fields.hpp"

#include "core/errors.hpp"
#include "core/quote.hpp"
#include "core/text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace crossroads::counts {

double parse_degrees(const std::string& file, long line, const std::string& column, const std::string& text,
                     double limit) {
    auto value = parse_double(text);
    if (!value || std::fabs(*value) > limit) {
        std::string bound = std::to_string(static_cast<int>(limit));
        throw InputError(file, line, column,
                         "expected a WGS 84 " + std::string(limit <= 90 ? "latitude" : "longitude") + " in degrees (-" +
                             bound + " to " + bound + "), got " + quoted_value(text));
    }
    return *value;
}

size_t edit_distance(const std::string& a_in, const std::string& b_in) {
    std::string a = to_lower(a_in), b = to_lower(b_in);
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string closest_name(const std::string& text, const std::vector<std::string>& candidates) {
    std::string best;
    size_t best_distance = std::max<size_t>(2, text.size() / 3) + 1;
    for (const auto& c : candidates) {
        // The distance is at least the difference in length: a 1 MB field is no misspelling, and
        // comparing it letter by letter would take seconds.
        size_t length_gap = text.size() > c.size() ? text.size() - c.size() : c.size() - text.size();
        if (length_gap >= best_distance) continue;
        size_t d = edit_distance(text, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    return best;
}

ClassKind class_kind(const std::string& label) {
    const std::string l = to_lower(trim(label));
    auto has = [&](const char* part) { return l.find(part) != std::string::npos; };
    if (has("motor")) return ClassKind::vehicles;  // motorcycles, motorbikes, motor vehicles
    if (has("total") || l == "all" || l.rfind("all ", 0) == 0) return ClassKind::total;
    if (has("pedestrian") || l == "ped" || l == "peds" || l.rfind("ped ", 0) == 0 || has("bicycl") || has("bike") ||
        has("cyclist"))
        return ClassKind::not_vehicles;
    return ClassKind::vehicles;
}

std::optional<Timestamp> parse_timestamp(const std::string& text) {
    std::string date, time;
    bool pm = false, am = false;
    std::string cell = trim(text);
    // ISO 8601 joins the date and the time with a 'T': "2024-05-14T07:00:00".
    if (auto t = cell.find('T');
        t != std::string::npos && t > 0 && std::isdigit(static_cast<unsigned char>(cell[t - 1])))
        cell[t] = ' ';
    for (const std::string& token : split(cell, ' ')) {
        if (token.empty()) continue;
        if (iequals(token, "pm"))
            pm = true;
        else if (iequals(token, "am"))
            am = true;
        else if (token.find(':') != std::string::npos)
            time = token;
        else if (token.find('/') != std::string::npos || token.find('-') != std::string::npos)
            date = token;
        else
            return std::nullopt;
    }
    if (time.empty()) return std::nullopt;
    auto seconds = parse_time_of_day(time);
    if (!seconds) return std::nullopt;
    if ((am || pm) && (*seconds < 3600 || *seconds >= 13 * 3600)) return std::nullopt;
    if (am && *seconds >= 12 * 3600) *seconds -= 12 * 3600;
    if (pm && *seconds < 12 * 3600) *seconds += 12 * 3600;
    return Timestamp{*seconds, date};
}

}  // namespace crossroads::counts
