#include "report/csv.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"

// The library's own strncpy of file names into a fixed buffer trips GCC's truncation warning.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <cmath>
#include <cstdio>

namespace crossroads::report {

std::string csv_field(const std::string& value) {
    if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
    std::string out = "\"";
    for (char c : value) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csv_number(double value, int decimals) {
    if (!std::isfinite(value)) return "";
    std::string s = format_fixed(value, decimals);
    if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

std::vector<std::string> split_csv_line(const std::string& line, const std::string& file, long line_number) {
    using quote = io::double_quote_escape<',', '"'>;
    using trimming = io::trim_chars<' ', '\t'>;
    std::string buffer = line;  // fccp splits and unescapes in place
    if (!buffer.empty() && buffer.back() == '\r') buffer.pop_back();
    std::vector<std::string> fields;
    try {
        char* rest = buffer.data();
        while (rest) {
            char *begin = nullptr, *end = nullptr;
            io::detail::chop_next_column<quote>(rest, begin, end);
            trimming::trim(begin, end);
            quote::unescape(begin, end);
            fields.emplace_back(begin, end);
        }
    } catch (const io::error::escaped_string_not_closed&) {
        throw InputError(file, line_number, "", "a quoted field is not closed (a '\"' is missing)");
    }
    return fields;
}

void CsvWriter::row(const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
        if (i) m_out << ',';
        m_out << csv_field(fields[i]);
    }
    m_out << '\n';
}

}  // namespace crossroads::report
