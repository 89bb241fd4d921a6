#pragma once
// Small text helpers used by the parsers.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crossroads {

std::string trim(std::string_view text);
std::string to_lower(std::string_view text);
// `text` when it is valid UTF-8; else read as Latin-1 (ISO 8859-1: each byte its own code
// point) and written as UTF-8, so that an 8-bit export ("Straße" in Latin-1) keeps its letters and
// every JSON or XML output stays valid UTF-8.
std::string as_utf8(std::string_view text);
std::vector<std::string> split(std::string_view text, char separator);
// The items with `separator` between them (the inverse of split).
std::string join(const std::vector<std::string>& items, std::string_view separator);
bool iequals(std::string_view a, std::string_view b);
// The 1-based line of a byte offset into `text` (pugixml's offset_debug() and parse-error offset,
// for located InputErrors); 0 when the offset is unknown (negative).
long line_at(std::string_view text, std::ptrdiff_t offset);
// Strict numbers: the whole (trimmed) text must be the number.
std::optional<long long> parse_integer(std::string_view text);
std::optional<double> parse_double(std::string_view text);
// "HH:MM", "HH:MM:SS", "24:00" or plain seconds, to seconds since midnight.
std::optional<double> parse_time_of_day(std::string_view text);
// Numbers as text, written one way (printf's rounding) for every output: `decimals` digits
// after the point (trailing zeros kept: 2.50), `digits` significant ones (%g: 0.25, 1e+06), a
// share as a percentage (0.5 -> "50.0%"). format::csv_number drops the trailing zeros.
std::string format_fixed(double value, int decimals);
std::string format_significant(double value, int digits);
std::string format_percent(double share, int decimals);
// The shortest text that reads back as exactly `value` (0.1 -> "0.1", 30 -> "30"): for numbers
// one program passes to another, where rounding would change what the other runs.
std::string format_exact(double value);
// Seconds to "HH:MM" (or "HH:MM:SS" when seconds are not whole minutes).
std::string format_time_of_day(double seconds);
// Hex SHA-256 of a file's bytes.
std::string sha256_file(const std::string& path);

}  // namespace crossroads
