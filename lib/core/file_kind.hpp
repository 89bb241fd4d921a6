#pragma once
// What an input file is, from its first bytes: the readers of text files (every CSV reader) ask
// before they parse, so that a workbook, a UTF-16 export or binary data gets a message that says
// what the file is and what to export instead, not a parse error about its first "line".
// The GRIDSMART .xls reader uses it as well, to recognise a workbook by its contents.
#include <filesystem>
#include <string>
#include <string_view>

namespace crossroads {

enum class FileKind {
    text,           // ASCII or UTF-8 (with or without a BOM), or another 8-bit text encoding
    utf16_text,     // a UTF-16 BOM (FF FE or FE FF), or the NUL every other byte that UTF-16 gives
    utf32_text,     // a UTF-32 BOM (FF FE 00 00 or 00 00 FE FF)
    ole2_document,  // D0 CF 11 E0 A1 B1 1A E1: an OLE2 compound file, e.g. an Excel 97-2003 .xls
    zip_archive,    // PK 03 04: a zip archive, e.g. an Excel .xlsx or an OpenDocument .ods
    binary,         // other NUL or control bytes: not a text file
};

// Looks at the first bytes of a file (`head`: up to the first 4 KB are used). A separate name
// from detect_file_kind(path), since a std::string converts to both a path and a string_view.
FileKind file_kind_of(std::string_view head);
// Reads the first 4 KB of `path`; a file that cannot be opened counts as text (the reader then
// says it cannot open it).
FileKind detect_file_kind(const std::filesystem::path& path);

// "a UTF-16 text file", "an Excel 97-2003 workbook (.xls, an OLE2 file)", ...
std::string describe(FileKind kind);

// For readers of CSV text: throws InputError naming `path` when it is not a text file, saying
// what it is and what to export instead, e.g. "counts.csv looks like a UTF-16 text file, not a
// CSV text file; save it as CSV UTF-8 (comma-separated)".
void require_text_file(const std::filesystem::path& path);

}  // namespace crossroads
