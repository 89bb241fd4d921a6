// Vendor counts files (lib/counts/workbook, gridsmart, miovision, sources): the six raw GRIDSMART
// workbooks against the tidy CSV made from them, record for record; the Miovision TMC fixture;
// workbooks written here (through libgsf's OLE2 writer) for the BIFF8 records and workbook kinds
// the real files do not have; and the files that are refused with what they are.
#include "core/errors.hpp"
#include "core/output.hpp"
#include "counts/counts.hpp"
#include "counts/workbook.hpp"
#include "support/fixtures.hpp"

#include <gsf/gsf-outfile-msole.h>
#include <gsf/gsf-outfile.h>
#include <gsf/gsf-output-stdio.h>
#include <gsf/gsf-utils.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

using namespace crossroads;
using namespace crossroads::counts;
namespace fs = std::filesystem;

namespace {

// --- a minimal BIFF8 writer, for workbooks the tests need ------------------------------------
struct Biff {
    std::string bytes;
    void record(uint16_t type, const std::string& data) {
        put16(type);
        put16(static_cast<uint16_t>(data.size()));
        bytes += data;
    }
    void put16(uint16_t v) {
        bytes += static_cast<char>(v & 0xFF);
        bytes += static_cast<char>(v >> 8);
    }
};
std::string u16(uint16_t v) {
    return {static_cast<char>(v & 0xFF), static_cast<char>(v >> 8)};
}
std::string u32(uint32_t v) {
    return u16(static_cast<uint16_t>(v & 0xFFFF)) + u16(static_cast<uint16_t>(v >> 16));
}
std::string f64(double v) {
    std::string s(8, '\0');
    std::memcpy(s.data(), &v, 8);
    return s;
}
std::string bof(uint16_t type) {
    return u16(0x0600) + u16(type) + std::string(12, '\0');
}
std::string cell(int row, int col) {
    return u16(static_cast<uint16_t>(row)) + u16(static_cast<uint16_t>(col)) + u16(0);
}
std::string label(int row, int col, const std::string& text) {
    return cell(row, col) + u16(static_cast<uint16_t>(text.size())) + std::string(1, '\0') + text;
}
std::string number(int row, int col, double v) {
    return cell(row, col) + f64(v);
}

struct SheetSpec {
    std::string name;
    std::vector<std::pair<uint16_t, std::string>> records;  // cell records
};

// Globals (with an optional SST and its CONTINUE parts), BOUNDSHEETs pointing at each sheet.
std::string workbook_stream(const std::vector<SheetSpec>& sheets,
                            const std::vector<std::pair<uint16_t, std::string>>& globals = {}) {
    std::vector<std::string> bodies;
    for (const auto& s : sheets) {
        Biff b;
        b.record(0x0809, bof(0x10));
        for (const auto& [type, data] : s.records) b.record(type, data);
        b.record(0x000A, "");
        bodies.push_back(b.bytes);
    }
    auto globals_with = [&](const std::vector<uint32_t>& offsets) {
        Biff g;
        g.record(0x0809, bof(0x05));
        for (const auto& [type, data] : globals) g.record(type, data);
        for (size_t i = 0; i < sheets.size(); ++i)
            g.record(0x0085, u32(offsets[i]) + std::string(2, '\0') +
                                 std::string(1, static_cast<char>(sheets[i].name.size())) + std::string(1, '\0') +
                                 sheets[i].name);
        g.record(0x000A, "");
        return g.bytes;
    };
    std::vector<uint32_t> offsets(sheets.size(), 0);
    size_t at = globals_with(offsets).size();
    for (size_t i = 0; i < sheets.size(); ++i) {
        offsets[i] = static_cast<uint32_t>(at);
        at += bodies[i].size();
    }
    std::string out = globals_with(offsets);
    for (const auto& b : bodies) out += b;
    return out;
}

fs::path write_ole(const fs::path& path, const std::string& stream_name, const std::string& stream) {
    gsf_init();
    GError* error = nullptr;
    GsfOutput* sink = gsf_output_stdio_new(path.c_str(), &error);
    EXPECT_NE(sink, nullptr);
    GsfOutfile* ole = gsf_outfile_msole_new(sink);
    GsfOutput* child = gsf_outfile_new_child(ole, stream_name.c_str(), FALSE);
    gsf_output_write(child, stream.size(), reinterpret_cast<const guint8*>(stream.data()));
    gsf_output_close(child);
    g_object_unref(child);
    gsf_output_close(GSF_OUTPUT(ole));
    g_object_unref(ole);
    g_object_unref(sink);
    return path;
}

// A GRIDSMART-like count sheet: two approaches, two 15-minute intervals; one blank (zero) cell.
SheetSpec gridsmart_sheet(const std::string& intersection) {
    SheetSpec s{"TurningMovementCount_1012024", {}};
    auto add = [&](uint16_t t, const std::string& d) { s.records.emplace_back(t, d); };
    add(0x0204, label(0, 5, "Turning Movement Counts"));
    add(0x0204, label(3, 0, "Intersection"));
    add(0x0204, label(3, 3, intersection));
    add(0x0204, label(4, 0, "Date"));
    add(0x0204, label(4, 3, "10/1/2024"));
    add(0x0204, cell(6, 0) + u16(0));  // an empty LABEL, as GRIDSMART writes them
    add(0x0204, label(6, 1, "Northbound"));
    add(0x0204, label(6, 3, "Westbound"));
    add(0x0204, label(7, 1, "R"));
    add(0x0204, label(7, 2, "L"));
    add(0x0204, label(7, 3, "T"));
    add(0x0204, label(8, 0, "07:00"));
    add(0x0203, number(8, 1, 4));
    add(0x0203, number(8, 2, 6));
    add(0x0203, number(8, 3, 30));
    add(0x0204, label(9, 0, "07:15"));
    add(0x0203, number(9, 1, 5));  // (9, 2) blank: no vehicle
    add(0x0203, number(9, 3, 28));
    add(0x0204, label(10, 0, "Total"));
    add(0x0203, number(10, 1, 9));
    return s;
}

template <class F>
std::string input_error(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no InputError";
}

}  // namespace

// The done-when of the vendor files: the six raw workbooks, read together, are the tidy CSV made
// from them, record for record; and each workbook alone is its site's part of it.
TEST(Vendor, GridsmartWorkbooksAreTheTidyCsv) {
    CROSSROADS_REQUIRE_REAL_DATA();
    const fs::path dir = test::chattanooga_dir();
    Table tidy = read_counts(dir / "tmc_15min_long.csv");
    Table raw = read_counts(dir / "gridsmart_raw");
    ASSERT_EQ(raw.files.size(), 6u);
    for (const auto& f : raw.files) EXPECT_EQ(f.layout, "gridsmart-xls") << f.path;
    ASSERT_EQ(raw.rows.size(), tidy.rows.size());
    ASSERT_EQ(raw.rows.size(), 7488u);  // 6 sites x 96 intervals x their 13 movements on average
    for (size_t i = 0; i < raw.rows.size(); ++i) {
        const CountRow& a = raw.rows[i];
        const CountRow& b = tidy.rows[i];
        ASSERT_EQ(std::tie(a.intersection, a.approach, a.movement, a.begin, a.end, a.count),
                  std::tie(b.intersection, b.approach, b.movement, b.begin, b.end, b.count))
            << "record " << i << ": " << a.intersection << " " << a.approach << a.movement << " " << a.begin;
    }
    EXPECT_EQ(to_long_csv(raw), to_long_csv(tidy));
    EXPECT_EQ(raw.names, tidy.names);
    // The Unassigned vehicles dropped, per site (the files come in name order, not site order).
    auto dropped = [](const Table& t) {
        std::map<std::string, double> out;
        for (const auto& d : t.dropped) out[d.intersection] += d.vehicles;
        return out;
    };
    EXPECT_EQ(dropped(raw), dropped(tidy));
    EXPECT_EQ(dropped(raw).at("0412"), 78622);
    // One workbook alone: its site only, the same records.
    Table amin = read_counts(dir / "gridsmart_raw" / "Shallowford+Amin_07112023.xls");
    ASSERT_EQ(amin.intersections(), std::vector<std::string>{"0412"});
    std::vector<CountRow> expected;
    for (const auto& r : tidy.rows)
        if (r.intersection == "0412") expected.push_back(r);
    ASSERT_EQ(amin.rows.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(amin.rows[i].count, expected[i].count) << i;
}

TEST(Vendor, GridsmartWorkbookWrittenHere) {
    fs::path dir = test::scratch_dir("vendor-gridsmart");
    fs::path xls = write_ole(dir / "export.dat", "Workbook",
                             workbook_stream({gridsmart_sheet("0007) Main St & Oak Ave"), {"Diagram", {}}}));
    Table t = read_counts(xls);
    ASSERT_EQ(t.files.size(), 1u);
    EXPECT_EQ(t.files[0].layout, "gridsmart-xls");
    EXPECT_EQ(t.names.at("0007"), "Main St & Oak Ave");
    EXPECT_EQ(to_long_csv(t),
              "intersection,approach,movement,begin,end,count\n"
              "0007,NB,L,07:00,07:15,6\n0007,NB,R,07:00,07:15,4\n0007,WB,T,07:00,07:15,30\n"
              "0007,NB,L,07:15,07:30,0\n0007,NB,R,07:15,07:30,5\n0007,WB,T,07:15,07:30,28\n");
    // Without the "<id>) " prefix the whole name is the id.
    fs::path plain = write_ole(dir / "plain.xls", "Workbook", workbook_stream({gridsmart_sheet("Main St & Oak Ave")}));
    EXPECT_EQ(read_counts(plain).intersections(), std::vector<std::string>{"Main St & Oak Ave"});
    // A count cell that is no whole number is located by row and column.
    SheetSpec bad = gridsmart_sheet("0007) Main St");
    bad.records.emplace_back(0x0203, number(9, 3, 2.5));
    fs::path badfile = write_ole(dir / "bad.xls", "Workbook", workbook_stream({bad}));
    EXPECT_EQ(input_error([&] { read_counts(badfile); }),
              badfile.string() + ":10: column 'D (Westbound T)': expected a whole number of vehicles, got '2.5'");
}

// Shared strings split by a CONTINUE record (a fresh flags byte there: 16-bit characters),
// LABELSST, RK, MULRK and a cached FORMULA number.
TEST(Vendor, WorkbookRecords) {
    fs::path dir = test::scratch_dir("vendor-records");
    std::string sst = u32(2) + u32(2) + u16(5) + std::string(1, '\0') + "Ab";  // "Ab" | "cde" in the CONTINUE
    std::string cont = std::string(1, '\1') + std::string("c\0d\0e\0", 6);
    std::string second = u16(2) + std::string(1, '\0') + "xy";
    SheetSpec s{"Counts", {}};
    s.records.emplace_back(0x00FD, cell(0, 0) + u32(0));
    s.records.emplace_back(0x00FD, cell(0, 1) + u32(1));
    s.records.emplace_back(0x027E, cell(1, 0) + u32((123u << 2) | 2u));  // integer RK
    s.records.emplace_back(0x00BD,
                           u16(2) + u16(1) + u16(0) + u32((7u << 2) | 2u) + u16(0) + u32((250u << 2) | 3u) + u16(2));
    s.records.emplace_back(0x0006, number(3, 0, 42.5) + std::string(6, '\0'));  // formula, cached 42.5
    fs::path xls =
        write_ole(dir / "records.xls", "Workbook", workbook_stream({s}, {{0x00FC, sst}, {0x003C, cont + second}}));
    Workbook book = read_workbook(xls);
    ASSERT_EQ(book.sheets.size(), 1u);
    const Sheet& sheet = book.sheets[0];
    EXPECT_EQ(sheet.name, "Counts");
    EXPECT_EQ(sheet.text(0, 0), "Abcde");
    EXPECT_EQ(sheet.text(0, 1), "xy");
    EXPECT_EQ(sheet.at(1, 0)->number, 123);
    EXPECT_EQ(sheet.at(2, 1)->number, 7);
    EXPECT_DOUBLE_EQ(sheet.at(2, 2)->number, 2.5);  // RK 250 / 100
    EXPECT_DOUBLE_EQ(sheet.at(3, 0)->number, 42.5);
    EXPECT_EQ(column_letters(0), "A");
    EXPECT_EQ(column_letters(27), "AB");
}

// Anything else gets what it is and what to export instead, whatever its name.
TEST(Vendor, OtherFilesSayWhatTheyAre) {
    fs::path dir = test::scratch_dir("vendor-kinds");
    SheetSpec other{"Sheet1", {{0x0204, label(0, 0, "hello")}}};
    fs::path workbook = write_ole(dir / "counts.csv", "Workbook", workbook_stream({other}));
    EXPECT_NE(
        input_error([&] { read_counts(workbook); })
            .find("an Excel 97-2003 workbook (sheets 'Sheet1') but not a GRIDSMART Turning Movement Counts export; "
                  "export the counts as CSV"),
        std::string::npos);
    fs::path biff5 = write_ole(dir / "old.xls", "Book", "\x09\x08\x08\x00\x00\x05\x05\x00\x00\x00\x00\x00");
    EXPECT_NE(input_error([&] { read_counts(biff5); }).find("an Excel 5.0/95 workbook (BIFF5)"), std::string::npos);
    fs::path word = write_ole(dir / "letter.xls", "WordDocument", "not a workbook");
    EXPECT_NE(input_error([&] { read_counts(word); }).find("an OLE2 compound file without a workbook"),
              std::string::npos);

    write_file_atomic(dir / "book.csv", std::string("PK\x03\x04", 4) + std::string(100, 'x'));
    EXPECT_NE(
        input_error([&] { read_counts(dir / "book.csv"); }).find("looks like a zip archive such as an Excel .xlsx"),
        std::string::npos);
    std::string utf16 = "\xFF\xFE";
    for (char c : std::string("intersection,approach\n")) utf16 += std::string{c, '\0'};
    write_file_atomic(dir / "unicode.csv", utf16);
    EXPECT_NE(input_error([&] { read_counts(dir / "unicode.csv"); }).find("UTF-16 text"), std::string::npos);
    write_file_atomic(dir / "noise.csv", std::string("\x01\x02\x00\x7f\x10garbage", 12));
    EXPECT_NE(input_error([&] { read_counts(dir / "noise.csv"); }).find("looks like binary data, not a CSV text file"),
              std::string::npos);
    write_file_atomic(dir / "empty.csv", "");
    EXPECT_EQ(input_error([&] { read_counts(dir / "empty.csv"); }),
              (dir / "empty.csv").string() + ": the file is empty; expected a header line");
}

TEST(Vendor, MiovisionTmcCsv) {
    fs::path file = test::source_dir() / "data/fixtures/counts/vendor/miovision_tmc.csv";
    Table t = read_counts(file);
    ASSERT_EQ(t.files.size(), 1u);
    EXPECT_EQ(t.files[0].layout, "miovision-tmc-csv");
    EXPECT_EQ(t.intersections(), std::vector<std::string>{"1001"});
    EXPECT_EQ(t.names.at("1001"), "Main St & 1st Ave");
    ASSERT_EQ(t.rows.size(), 24u);  // 4 intervals x SB and WB x R T L
    ASSERT_EQ(t.intervals().size(), 4u);
    EXPECT_EQ(t.intervals().back().end, 8 * 3600);
    auto count = [&](const std::string& approach, char movement, double begin) {
        for (const auto& r : t.rows)
            if (r.approach == approach && r.movement == movement && r.begin == begin) return r.count;
        return -1.0;
    };
    EXPECT_EQ(count("SB", 'T', 7 * 3600), 43);  // 41 lights + 2 articulated trucks
    EXPECT_EQ(count("SB", 'L', 7 * 3600), 5);   // the trucks' cell is blank
    EXPECT_EQ(count("WB", 'T', 7.75 * 3600), 61);
    EXPECT_EQ(t.warnings.size(), 2u);  // totals, and the pedestrians left out
    ReadOptions lights;
    lights.vehicle_class = "Lights";
    EXPECT_EQ(read_counts(file, lights).rows.front().count, 5);  // SB L 07:00 lights
    ReadOptions day;
    day.date = "2024-05-15";
    EXPECT_NE(input_error([&] { read_counts(file, day); }).find("no row has the date '2024-05-15'"), std::string::npos);
}

TEST(Vendor, MiovisionHoursAfterASubtotalRowAreRead) {
    // Exports with an hourly subtotal (or a blank row) between the hours: the table used to end
    // there, and the second hour was lost without a word. A peak-hour table below still ends it.
    fs::path dir = test::scratch_dir("vendor-miovision-subtotal");
    const std::string head =
        "Study Name,T\nSite Code,7\nStart Date,2024-05-14\n\n,Southbound,,\n,Right,Thru,Left\n"
        "Start Time,Lights,Lights,Lights\n";
    std::string hour;
    for (const char* t : {"07:00", "07:15", "07:30", "07:45"}) hour += std::string(t) + ",1,2,3\n";
    std::string second;
    for (const char* t : {"08:00", "08:15", "08:30", "08:45"}) second += std::string(t) + ",1,2,3\n";
    write_file_atomic(dir / "tmc.csv", head + hour + "Hourly Total,4,8,12\n" + second + "\nGrand Total,8,16,24\n" +
                                           "Peak Hour,,,\n07:15,1,2,3\n");
    Table t = read_counts(dir / "tmc.csv");
    EXPECT_EQ(t.intervals().size(), 8u);
    EXPECT_DOUBLE_EQ(t.total("7"), 48);  // 8 intervals x 6, the subtotals and the peak hour not read
}

// --counts DIR and several files: merged, a site in two files refused.
TEST(Vendor, SeveralFiles) {
    fs::path dir = test::scratch_dir("vendor-several");
    fs::path a = write_ole(dir / "a.xls", "Workbook", workbook_stream({gridsmart_sheet("0001) First St")}));
    fs::path b = write_ole(dir / "b.xls", "Workbook", workbook_stream({gridsmart_sheet("0002) Second St")}));
    Table both = read_counts(Sources({a, b}));
    EXPECT_EQ(both.intersections(), (std::vector<std::string>{"0001", "0002"}));
    EXPECT_EQ(both.rows.size(), 12u);
    EXPECT_EQ(to_long_csv(read_counts(dir)), to_long_csv(both));
    fs::path again = write_ole(dir / "c.xls", "Workbook", workbook_stream({gridsmart_sheet("0001) First St")}));
    EXPECT_NE(input_error([&] { read_counts(dir); }).find("intersection '0001' is also in an earlier counts file"),
              std::string::npos);
    fs::remove(again);
    fs::create_directories(dir / "none");
    EXPECT_NE(input_error([&] { read_counts(dir / "none"); }).find("the directory holds no counts files"),
              std::string::npos);
}

// Sites of several files share one interval grid, as the sites of one file do (counts/grid.hpp):
// 5-minute counts in one file are summed to the 15-minute ones of another; a site off the grid is
// refused naming its own file.
TEST(Vendor, SeveralFilesShareOneIntervalGrid) {
    fs::path dir = test::scratch_dir("vendor-grid");
    const std::string header = "intersection,approach,movement,begin,end,count\n";
    write_file_atomic(dir / "a.csv", header + "A,NB,T,08:00,08:15,30\nA,NB,T,08:15,08:30,40\n");
    write_file_atomic(dir / "b.csv", header + "B,NB,T,08:00,08:05,1\nB,NB,T,08:05,08:10,2\nB,NB,T,08:10,08:15,3\n");
    Table t = read_counts(Sources({dir / "a.csv", dir / "b.csv"}));
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(t.rows[2].intersection, "B");
    EXPECT_EQ(t.rows[2].begin, 8 * 3600.0);
    EXPECT_EQ(t.rows[2].end, 8 * 3600.0 + 900);
    EXPECT_EQ(t.rows[2].count, 6);
    EXPECT_TRUE(std::any_of(t.warnings.begin(), t.warnings.end(), [](const std::string& w) {
        return w.find("intersection 'B': its 3 shorter intervals are summed to the 15-minute intervals") !=
               std::string::npos;
    }));
    write_file_atomic(dir / "c.csv", header + "C,NB,T,08:05,08:20,1\n");
    try {
        read_counts(Sources({dir / "a.csv", dir / "c.csv"}));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "c.csv").string());
        EXPECT_NE(std::string(e.what()).find("does not line up with the 15-minute intervals"), std::string::npos)
            << e.what();
    }
}
