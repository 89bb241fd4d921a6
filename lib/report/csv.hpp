#pragma once
// CSV writing with RFC 4180 quoting, shared by every command's outputs, and the one splitter of
// CSV lines every reader uses.
#include <sstream>
#include <string>
#include <vector>

namespace crossroads::report {

std::string csv_field(const std::string& value);
std::string csv_number(double value, int decimals = 3);

// The fields of one CSV line by fast-cpp-csv-parser's RFC 4180 policy ("a,b" keeps its comma,
// "" is a quote), each trimmed of blanks outside its quotes; a trailing '\r' (a CRLF file read
// with getline) is dropped. An empty line gives one empty field. Throws InputError(file, line)
// when a quoted field is not closed. No multi-line fields.
std::vector<std::string> split_csv_line(const std::string& line, const std::string& file, long line_number);

class CsvWriter {
public:
    explicit CsvWriter(const std::vector<std::string>& header) { row(header); }
    void row(const std::vector<std::string>& fields);
    std::string str() const { return m_out.str(); }

private:
    std::ostringstream m_out;
};

}  // namespace crossroads::report
