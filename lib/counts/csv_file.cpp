#include "counts/csv_file.hpp"

#include "core/errors.hpp"
#include "core/file_kind.hpp"
#include "core/quote.hpp"
#include "core/text.hpp"
#include "report/csv.hpp"

// The library's own strncpy of file names into a fixed buffer trips GCC's truncation warning.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>

namespace crossroads::counts {

struct CsvFile::Reader {
    explicit Reader(const std::string& path) : lines(path) {}
    io::LineReader lines;
};

CsvFile::CsvFile(const std::filesystem::path& path) : m_file(path.string()) {
    require_text_file(path);  // a workbook or UTF-16 export is named as such, not parsed as lines
    try {
        m_reader = std::make_unique<Reader>(m_file);
    } catch (const io::error::base&) {
        throw InputError(m_file, "cannot open the file");
    }
    if (!read_record(m_header)) throw InputError(m_file, "the file is empty; expected a header line");
    m_header_line = m_line;
}

CsvFile::~CsvFile() = default;

bool CsvFile::read_record(std::vector<std::string>& fields) {
    while (true) {
        char* line = nullptr;
        try {
            line = m_reader->lines.next_line();
        } catch (const io::error::base& e) {
            throw InputError(m_file, m_line + 1, "", e.what());
        }
        if (!line) break;
        m_line = static_cast<long>(m_reader->lines.get_file_line());
        if (trim(line).empty()) continue;
        fields = report::split_csv_line(line, m_file, m_line);
        return true;
    }
    return false;
}

bool CsvFile::next(std::vector<std::string>& fields) {
    return read_record(fields);
}

std::string normal_column_name(const std::string& text) {
    std::string out = to_lower(trim(text));
    for (char& c : out)
        if (c == ' ' || c == '-') c = '_';
    return out;
}

HeaderColumns match_header(const CsvFile& csv, const std::vector<ColumnSpec>& specs) {
    HeaderColumns out;
    out.index.assign(specs.size(), -1);
    const auto& header = csv.header();
    for (size_t i = 0; i < header.size(); ++i) {
        std::string n = normal_column_name(header[i]);
        size_t found = specs.size();
        for (size_t c = 0; c < specs.size() && found == specs.size(); ++c)
            if (std::find(specs[c].names.begin(), specs[c].names.end(), n) != specs[c].names.end()) found = c;
        if (found == specs.size()) {
            out.unknown.push_back(i);
            continue;
        }
        if (out.index[found] >= 0)
            throw InputError(csv.file(), csv.header_line(), header[i],
                             "columns '" + header[static_cast<size_t>(out.index[found])] + "' and '" + header[i] +
                                 "' both give the " + specs[found].canonical + "; keep one");
        out.index[found] = static_cast<int>(i);
    }
    return out;
}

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

}  // namespace crossroads::counts
