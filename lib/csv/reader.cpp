#include "csv/reader.hpp"

#include "core/errors.hpp"
#include "core/file_kind.hpp"
#include "core/text.hpp"

// The library's own strncpy of file names into a fixed buffer trips GCC's truncation warning.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <algorithm>

namespace crossroads::csv {

std::vector<std::string> split_line(const std::string& line, const std::string& file, long line_number) {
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

struct Records::Reader {
    explicit Reader(const std::string& path) : lines(path) {}
    io::LineReader lines;
};

Records::Records(const std::filesystem::path& path) : m_file(path.string()) {
    require_text_file(path);  // a workbook or UTF-16 export is named as such, not parsed as lines
    try {
        m_reader = std::make_unique<Reader>(m_file);
    } catch (const io::error::base&) {
        throw InputError(m_file, "cannot open the file");
    }
}

Records::~Records() = default;

bool Records::next(std::vector<std::string>& fields) {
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
        fields = split_line(as_utf8(line), m_file, m_line);
        return true;
    }
    return false;
}

File::File(const std::filesystem::path& path) : m_records(path) {
    if (!m_records.next(m_header)) throw InputError(file(), "the file is empty; expected a header line");
    m_header_line = m_records.line();
}

std::string normal_column_name(const std::string& text) {
    std::string out = to_lower(trim(text));
    for (char& c : out)
        if (c == ' ' || c == '-') c = '_';
    return out;
}

HeaderColumns match_header(const File& csv, const std::vector<ColumnSpec>& specs) {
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

}  // namespace crossroads::csv
