#include "counts/workbook.hpp"

#include "core/errors.hpp"

#include <gsf/gsf-infile-msole.h>
#include <gsf/gsf-infile.h>
#include <gsf/gsf-input-stdio.h>
#include <gsf/gsf-utils.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>

namespace crossroads::counts {
namespace fs = std::filesystem;

const Cell* Sheet::at(int row, int column) const {
    auto it = cells.find({row, column});
    return it == cells.end() ? nullptr : &it->second;
}

std::string Sheet::text(int row, int column) const {
    const Cell* c = at(row, column);
    return c && c->is_text ? c->text : std::string();
}

std::string column_letters(int column) {
    std::string out;
    for (int c = column + 1; c > 0; c = (c - 1) / 26) out.insert(out.begin(), static_cast<char>('A' + (c - 1) % 26));
    return out;
}

namespace {

// BIFF8 record types ([MS-XLS] 2.3) that carry what a counts table needs.
enum : uint16_t {
    r_formula = 0x0006,
    r_eof = 0x000A,
    r_filepass = 0x002F,
    r_continue = 0x003C,
    r_boundsheet = 0x0085,
    r_mulrk = 0x00BD,
    r_sst = 0x00FC,
    r_labelsst = 0x00FD,
    r_number = 0x0203,
    r_label = 0x0204,
    r_string = 0x0207,
    r_rk = 0x027E,
    r_bof = 0x0809,
};

struct Record {
    uint16_t type = 0;
    size_t offset = 0;  // of its header in the stream
    std::string_view data;
    std::vector<std::string_view> continues;  // the CONTINUE records that follow it
};

uint16_t u16(std::string_view d, size_t at) {
    return static_cast<uint16_t>(static_cast<unsigned char>(d[at]) | static_cast<unsigned char>(d[at + 1]) << 8);
}
uint32_t u32(std::string_view d, size_t at) {
    return u16(d, at) | static_cast<uint32_t>(u16(d, at + 2)) << 16;
}
double f64(std::string_view d, size_t at) {
    double v;
    std::memcpy(&v, d.data() + at, 8);  // little-endian IEEE 754, as on every Debian target we build for
    return v;
}

// An RK number: a 30-bit integer or the high 30 bits of a double, maybe divided by 100.
double rk_value(uint32_t rk) {
    double v;
    if (rk & 2) {
        v = static_cast<double>(static_cast<int32_t>(rk) >> 2);
    } else {
        uint64_t bits = static_cast<uint64_t>(rk & 0xFFFFFFFCu) << 32;
        std::memcpy(&v, &bits, 8);
    }
    return (rk & 1) ? v / 100 : v;
}

void append_utf8(std::string& out, uint32_t c) {
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | c >> 6);
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xE0 | c >> 12);
        out += static_cast<char>(0x80 | (c >> 6 & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

class BadRecord : public std::exception {};

// Reads XLUnicodeString characters ([MS-XLS] 2.5.294) across a record and its CONTINUE records:
// a string that crosses into a CONTINUE starts that part with a fresh flags byte.
class StringReader {
public:
    explicit StringReader(const Record& r) : m_record(r), m_part(r.data) {}
    size_t remaining() const { return m_part.size() - m_at; }
    uint8_t byte() {
        next_part_if_done();
        return static_cast<uint8_t>(m_part[m_at++]);
    }
    uint16_t word() {
        uint16_t lo = byte();
        return static_cast<uint16_t>(lo | byte() << 8);
    }
    void skip(size_t n) {
        while (n > 0) {
            next_part_if_done();
            size_t k = std::min(n, remaining());
            m_at += k;
            n -= k;
        }
    }
    // count characters, the first flags byte already read.
    std::string chars(size_t count, bool wide) {
        std::string out;
        while (count > 0) {
            if (remaining() == 0) {
                next_part();
                wide = (byte() & 1) != 0;
            }
            uint32_t c = wide ? word() : byte();
            append_utf8(out, c);
            --count;
        }
        return out;
    }
    // A whole XLUnicodeRichExtendedString (the SST's strings): length, flags, runs, extension.
    std::string rich_string() {
        size_t count = word();
        uint8_t flags = byte();
        size_t runs = (flags & 8) ? word() : 0;
        size_t ext = (flags & 4) ? (static_cast<size_t>(word()) | static_cast<size_t>(word()) << 16) : 0;
        std::string s = chars(count, flags & 1);
        skip(runs * 4 + ext);
        return s;
    }

private:
    void next_part_if_done() {
        if (remaining() == 0) next_part();
    }
    void next_part() {
        if (m_next >= m_record.continues.size()) throw BadRecord();
        m_part = m_record.continues[m_next++];
        m_at = 0;
        if (m_part.empty()) throw BadRecord();
    }
    const Record& m_record;
    std::string_view m_part;
    size_t m_at = 0;
    size_t m_next = 0;
};

std::vector<Record> split_records(std::string_view stream) {
    std::vector<Record> out;
    size_t at = 0;
    while (at + 4 <= stream.size()) {
        uint16_t type = u16(stream, at), size = u16(stream, at + 2);
        if (at + 4 + size > stream.size()) throw BadRecord();
        std::string_view data = stream.substr(at + 4, size);
        if (type == r_continue && !out.empty())
            out.back().continues.push_back(data);
        else
            out.push_back({type, at, data, {}});
        at += 4 + size;
    }
    return out;
}

void need(const Record& r, size_t bytes) {
    if (r.data.size() < bytes) throw BadRecord();
}

Cell text_cell(std::string text) {
    Cell c;
    c.is_text = true;
    c.text = std::move(text);
    return c;
}

Cell number_cell(double v) {
    Cell c;
    c.number = v;
    return c;
}

// One cell record into the sheet; the string of a text formula comes in the STRING record after it.
void add_cell(Sheet& sheet, const Record& r, const std::vector<std::string>& sst,
              std::pair<int, int>& pending_formula) {
    auto put = [&](size_t row, size_t col, Cell c) {
        sheet.cells[{static_cast<int>(row), static_cast<int>(col)}] = std::move(c);
    };
    switch (r.type) {
        case r_number:
            need(r, 14);
            put(u16(r.data, 0), u16(r.data, 2), number_cell(f64(r.data, 6)));
            break;
        case r_rk:
            need(r, 10);
            put(u16(r.data, 0), u16(r.data, 2), number_cell(rk_value(u32(r.data, 6))));
            break;
        case r_mulrk: {
            need(r, 6);
            size_t row = u16(r.data, 0), first = u16(r.data, 2);
            for (size_t i = 0; 4 + i * 6 + 6 <= r.data.size() - 2; ++i)
                put(row, first + i, number_cell(rk_value(u32(r.data, 4 + i * 6 + 2))));
            break;
        }
        case r_labelsst: {
            need(r, 10);
            uint32_t index = u32(r.data, 6);
            if (index >= sst.size()) throw BadRecord();
            put(u16(r.data, 0), u16(r.data, 2), text_cell(sst[index]));
            break;
        }
        case r_label: {
            // An empty LABEL is 8 bytes with no flags byte: a blank text cell, as GRIDSMART writes it.
            need(r, 8);
            StringReader s(r);
            s.skip(6);
            size_t count = s.word();
            put(u16(r.data, 0), u16(r.data, 2), text_cell(count == 0 ? std::string() : s.chars(count, s.byte() & 1)));
            break;
        }
        case r_formula: {
            need(r, 20);
            size_t row = u16(r.data, 0), col = u16(r.data, 2);
            // A cached result whose last two bytes are 0xFFFF is not a number; type 0 is a string.
            if (u16(r.data, 12) != 0xFFFF)
                put(row, col, number_cell(f64(r.data, 6)));
            else if (static_cast<unsigned char>(r.data[6]) == 0)
                pending_formula = {static_cast<int>(row), static_cast<int>(col)};
            break;
        }
        case r_string: {
            if (pending_formula.first < 0) break;
            StringReader s(r);
            size_t count = s.word();
            sheet.cells[pending_formula] = text_cell(count == 0 ? std::string() : s.chars(count, s.byte() & 1));
            pending_formula = {-1, -1};
            break;
        }
        default:
            break;
    }
}

std::vector<std::string> shared_strings(const Record& r) {
    need(r, 8);
    StringReader s(r);
    s.skip(4);
    uint32_t unique = s.word() | static_cast<uint32_t>(s.word()) << 16;
    std::vector<std::string> out;
    // The count is the file's claim: no more strings than bytes left, so a bad count cannot allocate.
    out.reserve(std::min<size_t>(unique, r.data.size()));
    for (uint32_t i = 0; i < unique; ++i) out.push_back(s.rich_string());
    return out;
}

std::string stream_of(const fs::path& path, const std::string& file) {
    gsf_init();
    GError* error = nullptr;
    std::unique_ptr<GsfInput, void (*)(void*)> input(gsf_input_stdio_new(path.c_str(), &error), g_object_unref);
    if (!input) {
        if (error) g_error_free(error);
        throw InputError(file, "cannot open the file");
    }
    GsfInfile* raw = gsf_infile_msole_new(input.get(), &error);
    if (!raw) {
        std::string why = error ? error->message : "not a compound file";
        if (error) g_error_free(error);
        throw InputError(
            file, "a damaged OLE2 compound file (" + why + "); open it in a spreadsheet and save it again as CSV");
    }
    std::unique_ptr<GsfInfile, void (*)(void*)> ole(raw, g_object_unref);
    GsfInput* child = gsf_infile_child_by_name(ole.get(), "Workbook");
    if (!child) {
        if (GsfInput* old = gsf_infile_child_by_name(ole.get(), "Book")) {
            g_object_unref(old);
            throw InputError(file, "an Excel 5.0/95 workbook (BIFF5); save it as Excel 97-2003 (.xls) or as CSV");
        }
        throw InputError(file,
                         "an OLE2 compound file without a workbook (a Word or other Office document?); "
                         "export the counts as CSV or as the vendor's .xls");
    }
    std::unique_ptr<GsfInput, void (*)(void*)> book(child, g_object_unref);
    // A damaged directory may claim any size: never more than the file holds.
    gsf_off_t size = gsf_input_size(book.get());
    if (size < 0 || static_cast<uintmax_t>(size) > fs::file_size(path))
        throw InputError(file, "a damaged Excel workbook (its workbook stream is larger than the file)");
    std::string bytes(static_cast<size_t>(size), '\0');
    if (!bytes.empty() && !gsf_input_read(book.get(), bytes.size(), reinterpret_cast<guint8*>(bytes.data())))
        throw InputError(file, "the workbook stream cannot be read (a truncated file?)");
    return bytes;
}

// Sheet records between each worksheet's BOF and EOF, found by the BOUNDSHEET offsets.
Workbook parse_stream(std::string_view stream, const std::string& file) {
    std::vector<Record> records = split_records(stream);
    if (records.empty() || records[0].type != r_bof || records[0].data.size() < 4 || u16(records[0].data, 0) != 0x0600)
        throw InputError(
            file, "an Excel workbook older than Excel 97 (not BIFF8); save it as Excel 97-2003 (.xls) or as CSV");
    std::vector<std::pair<uint32_t, std::string>> sheets;  // offset of its BOF, name
    std::vector<std::string> sst;
    for (const Record& r : records) {
        if (r.type == r_eof) break;
        if (r.type == r_filepass)
            throw InputError(file,
                             "the workbook is encrypted (password protected); save it without a password, or as CSV");
        if (r.type == r_sst) sst = shared_strings(r);
        if (r.type == r_boundsheet) {
            need(r, 8);
            // Worksheets only (type 0): charts, macro sheets and VB modules hold no counts.
            if (static_cast<unsigned char>(r.data[5]) != 0) continue;
            StringReader s(r);
            s.skip(6);
            size_t count = s.byte();
            sheets.emplace_back(u32(r.data, 0), s.chars(count, s.byte() & 1));
        }
    }
    // Records are in stream order: a sheet's BOF is found by binary search on its offset.
    Workbook book;
    for (const auto& [offset, name] : sheets) {
        Sheet sheet;
        sheet.name = name;
        auto it = std::lower_bound(records.begin(), records.end(), offset,
                                   [](const Record& r, uint32_t at) { return r.offset < at; });
        if (it == records.end() || it->offset != offset || it->type != r_bof) throw BadRecord();
        std::pair<int, int> pending{-1, -1};
        for (++it; it != records.end() && it->type != r_eof; ++it) add_cell(sheet, *it, sst, pending);
        book.sheets.push_back(std::move(sheet));
    }
    return book;
}

}  // namespace

Workbook read_workbook(const fs::path& path) {
    const std::string file = path.string();
    std::string stream = stream_of(path, file);
    try {
        return parse_stream(stream, file);
    } catch (const BadRecord&) {
        throw InputError(
            file,
            "a damaged Excel workbook (a record runs past its end); open it in a spreadsheet and save it again as CSV");
    }
}

}  // namespace crossroads::counts
