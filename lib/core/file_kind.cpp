#include "core/file_kind.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <fstream>

namespace crossroads {

namespace {

constexpr size_t kHeadBytes = 4096;

bool starts_with(std::string_view head, std::string_view magic) {
    return head.substr(0, magic.size()) == magic;
}

// UTF-16 without a BOM: ASCII text gives a NUL in every other byte (the high byte of each unit).
bool looks_like_bomless_utf16(std::string_view head) {
    size_t units = head.size() / 2;
    if (units < 2) return false;
    size_t even_nuls = 0, odd_nuls = 0;
    for (size_t i = 0; i + 1 < head.size(); i += 2) {
        even_nuls += head[i] == '\0';
        odd_nuls += head[i + 1] == '\0';
    }
    // Nearly every unit has its NUL on one side and almost none on the other.
    auto mostly = [&](size_t n) { return n * 10 >= units * 8; };
    auto hardly = [&](size_t n) { return n * 10 <= units; };
    return (mostly(odd_nuls) && hardly(even_nuls)) || (mostly(even_nuls) && hardly(odd_nuls));
}

// Control bytes other than tab, line feed, form feed and carriage return do not occur in text;
// a NUL never does. More than 1 in 100 of them is binary data (a few stray ones are tolerated,
// e.g. an end-of-file 0x1A).
bool looks_binary(std::string_view head) {
    size_t control = 0;
    for (unsigned char c : head) {
        if (c == 0) return true;
        if ((c < 0x20 && c != '\t' && c != '\n' && c != '\f' && c != '\r') || c == 0x7f) ++control;
    }
    return control * 100 > head.size();
}

}  // namespace

FileKind file_kind_of(std::string_view head) {
    head = head.substr(0, std::min(head.size(), kHeadBytes));
    if (starts_with(head, std::string_view("\xFF\xFE\x00\x00", 4)) ||
        starts_with(head, std::string_view("\x00\x00\xFE\xFF", 4)))
        return FileKind::utf32_text;
    if (starts_with(head, "\xFF\xFE") || starts_with(head, "\xFE\xFF")) return FileKind::utf16_text;
    if (starts_with(head, "\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1")) return FileKind::ole2_document;
    if (starts_with(head, "PK\x03\x04")) return FileKind::zip_archive;
    if (looks_like_bomless_utf16(head)) return FileKind::utf16_text;
    if (looks_binary(head)) return FileKind::binary;
    return FileKind::text;
}

FileKind detect_file_kind(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return FileKind::text;
    std::string head(kHeadBytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    return file_kind_of(head);
}

std::string describe(FileKind kind) {
    switch (kind) {
        case FileKind::text:
            return "a text file";
        case FileKind::utf16_text:
            return "a UTF-16 text file";
        case FileKind::utf32_text:
            return "a UTF-32 text file";
        case FileKind::ole2_document:
            return "an Excel 97-2003 workbook (.xls, an OLE2 compound file)";
        case FileKind::zip_archive:
            return "a zip archive such as an Excel .xlsx or OpenDocument .ods workbook";
        case FileKind::binary:
            return "binary data";
    }
    return "an unknown kind of file";
}

void require_text_file(const std::filesystem::path& path) {
    FileKind kind = detect_file_kind(path);
    if (kind == FileKind::text) return;
    std::string what =
        kind == FileKind::utf16_text || kind == FileKind::utf32_text ? "save it as CSV UTF-8 (comma-separated) instead"
        : kind == FileKind::binary ? "expected a comma-separated text file (CSV, UTF-8); is this the right file?"
                                   : "open it in a spreadsheet and save the sheet as CSV UTF-8 (comma-separated)";
    throw InputError(path.string(),
                     path.filename().string() + " looks like " + describe(kind) + ", not a CSV text file; " + what);
}

}  // namespace crossroads
