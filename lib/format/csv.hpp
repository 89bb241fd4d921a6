#pragma once
// CSV writing with RFC 4180 quoting, shared by every command's outputs (reading is csv/reader.hpp).
#include <sstream>
#include <string>
#include <vector>

namespace crossroads::format {

std::string csv_field(const std::string& value);
std::string csv_number(double value, int decimals = 3);

class CsvWriter {
public:
    explicit CsvWriter(const std::vector<std::string>& header) { row(header); }
    void row(const std::vector<std::string>& fields);
    std::string str() const { return m_out.str(); }

private:
    std::ostringstream m_out;
};

}  // namespace crossroads::format
