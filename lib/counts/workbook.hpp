#pragma once
// Vendor counts files come as they come: a CSV, an Excel 97-2003 workbook, or something a
// spreadsheet saved by mistake. core/file_kind.hpp tells them apart from their first bytes; this
// header reads the cells of a BIFF8 (.xls) workbook.
//
// Why not freexl (and so GDAL's XLS driver, which is freexl)? Debian 12's freexl 1.0.6 refuses any
// BIFF8 LABEL record holding an empty string as a "crafted file" (FREEXL_CRAFTED_FILE, its fix for
// TALOS-2017-430), and then loses that code: freexl_open returns FREEXL_OK with a NULL handle, and
// ogrinfo says "unable to open". GRIDSMART exports write such empty labels (three per
// Chattanooga file). freexl_open_info works only because it skips the cell records. So the OLE2
// container is read by libgsf (GNOME's structured file library, the one gnumeric reads .xls with)
// and only the few BIFF8 cell records are decoded here.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace crossroads::counts {

struct Cell {
    bool is_text = false;
    std::string text;  // UTF-8
    double number = 0;
};

struct Sheet {
    std::string name;
    std::map<std::pair<int, int>, Cell> cells;  // (row, column), both from 0; blank cells absent
    const Cell* at(int row, int column) const;
    std::string text(int row, int column) const;  // the text of a text cell, else ""
};

struct Workbook {
    std::vector<Sheet> sheets;  // worksheets in the workbook's order (charts and macros left out)
};

// Reads every worksheet of an Excel 97-2003 (BIFF8) workbook: text cells (LABEL, LABELSST with the
// shared strings and their CONTINUE records) and numbers (NUMBER, RK, MULRK, cached FORMULA
// results). Throws InputError naming the file, and saying what to export instead, for an OLE2
// file without a workbook (a Word document ...), an Excel 5/95 workbook, an encrypted one, or a
// damaged record.
Workbook read_workbook(const std::filesystem::path& path);

// Column letters as a spreadsheet shows them (0 -> "A", 27 -> "AB"), for messages.
std::string column_letters(int column);

}  // namespace crossroads::counts
