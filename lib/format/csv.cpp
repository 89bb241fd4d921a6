#include "format/csv.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"

#include <cmath>
#include <cstdio>

namespace crossroads::format {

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

void CsvWriter::row(const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
        if (i) m_out << ',';
        m_out << csv_field(fields[i]);
    }
    m_out << '\n';
}

}  // namespace crossroads::format
