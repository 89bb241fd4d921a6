#pragma once
// A CSV file read line by line with fast-cpp-csv-parser: its LineReader (BOM, \r\n, long files),
// fields split by report::split_csv_line (the project's one splitter). CSVReader itself wants a fixed
// column count at compile time, which fits neither the wide count form (one column per movement)
// nor the optional and aliased columns, so the header is matched by hand (see counts.cpp).
// Shared by the counts and the sites readers so both split and locate fields the same way.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::counts {

class CsvFile {
public:
    // Opens the file and reads its header (the first non-blank line). Throws InputError naming
    // the file when it cannot be opened, is not a text file (require_text_file: a workbook, UTF-16,
    // binary data) or has no header.
    explicit CsvFile(const std::filesystem::path& path);
    ~CsvFile();
    CsvFile(const CsvFile&) = delete;
    CsvFile& operator=(const CsvFile&) = delete;

    const std::string& file() const { return m_file; }
    const std::vector<std::string>& header() const { return m_header; }  // trimmed, unquoted
    long header_line() const { return m_header_line; }
    // The next non-blank record, trimmed and unquoted; false at the end of the file.
    bool next(std::vector<std::string>& fields);
    long line() const { return m_line; }  // line number of the last record read

private:
    bool read_record(std::vector<std::string>& fields);
    struct Reader;
    std::unique_ptr<Reader> m_reader;
    std::string m_file;
    std::vector<std::string> m_header;
    long m_header_line = 0;
    long m_line = 0;
};

// Header names are matched ignoring case and surrounding blanks, and spaces or dashes count as
// underscores, so that "Interval Start" is interval_start.
std::string normal_column_name(const std::string& text);

// A column a reader accepts: its canonical name (used in messages) and its accepted spellings
// (lower case, '_' for spaces).
struct ColumnSpec {
    std::string canonical;
    std::vector<std::string> names;
};

// Where each accepted column is in a header.
struct HeaderColumns {
    std::vector<int> index;       // per spec: header position, or -1 when absent
    std::vector<size_t> unknown;  // header positions that match no spec
    bool has(size_t spec) const { return index[spec] >= 0; }
};

// Matches the header against the specs. Throws InputError (header line, the second column) when
// two columns give the same thing (e.g. both `site` and `intersection`).
HeaderColumns match_header(const CsvFile& csv, const std::vector<ColumnSpec>& specs);

// A WGS 84 coordinate in degrees, at most `limit` (90 for a latitude, 180 for a longitude) in
// magnitude; otherwise an InputError at file:line, column.
double parse_degrees(const std::string& file, long line, const std::string& column, const std::string& text,
                     double limit);

// Levenshtein distance, case-insensitive (for "did you mean" hints).
size_t edit_distance(const std::string& a, const std::string& b);
// The candidate closest to `text` if it is close enough to be a plausible misspelling
// (distance at most max(2, length / 3)), else empty.
std::string closest_name(const std::string& text, const std::vector<std::string>& candidates);

}  // namespace crossroads::counts
