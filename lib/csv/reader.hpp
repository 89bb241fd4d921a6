#pragma once
// Every CSV file the project reads goes through here: counts, sites, movement tables, UTDF
// timing and eval's results. Lines come from fast-cpp-csv-parser's LineReader (UTF-8 BOM, \r\n,
// long files), and fields from one RFC 4180 splitter, so that every reader trims, unquotes and
// locates its errors the same way. fccp's CSVReader itself wants a fixed column count at
// compile time, which fits neither the wide count form (one column per movement) nor optional
// and aliased columns, so headers are matched here by name (match_header).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::csv {

// The fields of one CSV line by fast-cpp-csv-parser's RFC 4180 policy ("a,b" keeps its comma,
// "" is a quote), each trimmed of blanks outside its quotes; a trailing '\r' is dropped. An empty
// line gives one empty field. Throws InputError(file, line) when a quoted field is not closed. No
// multi-line fields.
std::vector<std::string> split_line(const std::string& line, const std::string& file, long line_number);

// The non-blank records of a file, in order, each with its line number: for files whose first
// record is not a header (UTDF's sections).
class Records {
public:
    // Throws InputError naming the file when it cannot be opened or is not a text file
    // (require_text_file: a workbook, UTF-16, binary data).
    explicit Records(const std::filesystem::path& path);
    ~Records();
    Records(const Records&) = delete;
    Records& operator=(const Records&) = delete;

    const std::string& file() const { return m_file; }
    // The next record whose line is not blank, trimmed and unquoted; false at the end.
    bool next(std::vector<std::string>& fields);
    long line() const { return m_line; }  // line number of the last record read

private:
    struct Reader;
    std::unique_ptr<Reader> m_reader;
    std::string m_file;
    long m_line = 0;
};

// A CSV file with a header: the first non-blank line.
class File {
public:
    // Opens the file and reads its header. Throws InputError naming the file as Records does, or
    // when the file has no header.
    explicit File(const std::filesystem::path& path);

    const std::string& file() const { return m_records.file(); }
    const std::vector<std::string>& header() const { return m_header; }  // trimmed, unquoted
    long header_line() const { return m_header_line; }
    // The next non-blank record; false at the end of the file.
    bool next(std::vector<std::string>& fields) { return m_records.next(fields); }
    long line() const { return m_records.line(); }  // line number of the last record read

private:
    Records m_records;
    std::vector<std::string> m_header;
    long m_header_line = 0;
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
HeaderColumns match_header(const File& csv, const std::vector<ColumnSpec>& specs);

}  // namespace crossroads::csv
