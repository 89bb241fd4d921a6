// What a file is, from its bytes (core/file_kind.hpp); messages that quote a value (quoted), the
// ranges of numeric options (core/ranges.hpp) and warnings under CROSSROADS_QUIET (progress.hpp).
#include "core/errors.hpp"
#include "core/file_kind.hpp"
#include "core/progress.hpp"
#include "core/quote.hpp"
#include "core/ranges.hpp"
#include "core/text.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {
std::string bytes(std::initializer_list<unsigned char> list) {
    return std::string(list.begin(), list.end());
}

std::string utf16le(const std::string& ascii) {
    std::string out;
    for (char c : ascii) out += std::string{c, '\0'};
    return out;
}
}  // namespace

TEST(FileKind, TextInEveryEightBitForm) {
    EXPECT_EQ(file_kind_of("intersection,approach\na,NB\n"), FileKind::text);
    EXPECT_EQ(file_kind_of("\xEF\xBB\xBFsite,count\r\n"), FileKind::text);  // UTF-8 BOM
    EXPECT_EQ(file_kind_of("Stra\xDF"
                           "e,caf\xE9\n"),
              FileKind::text);  // Latin-1
    EXPECT_EQ(file_kind_of(""), FileKind::text);
}

TEST(FileKind, Utf16AndUtf32WithOrWithoutBom) {
    EXPECT_EQ(file_kind_of(bytes({0xFF, 0xFE}) + utf16le("a,b\n")), FileKind::utf16_text);
    EXPECT_EQ(file_kind_of(bytes({0xFE, 0xFF, 0, 'a', 0, ','})), FileKind::utf16_text);
    EXPECT_EQ(file_kind_of(utf16le("intersection,approach,movement\n")), FileKind::utf16_text);
    EXPECT_EQ(file_kind_of(bytes({0xFF, 0xFE, 0, 0, 'a', 0, 0, 0})), FileKind::utf32_text);
}

TEST(FileKind, WorkbooksAndBinaryData) {
    EXPECT_EQ(file_kind_of(bytes({0xD0, 0xCF, 0x11, 0xE0, 0xA1, 0xB1, 0x1A, 0xE1, 0, 0})), FileKind::ole2_document);
    EXPECT_EQ(file_kind_of(std::string_view("PK\x03\x04\x14\x00", 6)), FileKind::zip_archive);
    EXPECT_EQ(file_kind_of(std::string_view("abc\0def", 7)), FileKind::binary);
    std::string controls(200, 'a');
    for (size_t i = 0; i < controls.size(); i += 20) controls[i] = '\x01';
    EXPECT_EQ(file_kind_of(controls), FileKind::binary);
}

TEST(FileKind, ReadersGetAMessageThatSaysWhatToExport) {
    fs::path xls = test::source_dir() / "data/fixtures/counts/workbook.xls";
    EXPECT_EQ(detect_file_kind(xls), FileKind::ole2_document);
    try {
        require_text_file(xls);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), xls.string());
        EXPECT_EQ(e.detail(),
                  "workbook.xls looks like an Excel 97-2003 workbook (.xls, an OLE2 compound file), not a "
                  "CSV text file; open it in a spreadsheet and save the sheet as CSV UTF-8 (comma-separated)");
    }
    EXPECT_NO_THROW(require_text_file(test::source_dir() / "data/fixtures/counts/good.csv"));
}

TEST(Text, QuotedValuesAreCutAtSixtyBytes) {
    EXPECT_EQ(quoted_value("twelve"), "'twelve'");
    std::string huge(1 << 20, 'x');
    EXPECT_EQ(quoted_value(huge), "'" + std::string(60, 'x') + "...' (1048576 bytes)");
    // Never inside a UTF-8 character: "é" is two bytes, so 59 of them and the cut lands mid-way.
    std::string accents = "a";
    for (int i = 0; i < 40; ++i) accents += "\xC3\xA9";
    EXPECT_EQ(quoted_value(accents).substr(0, 60), "'" + accents.substr(0, 59));
    // An InputError's column is quoted the same way.
    EXPECT_EQ(InputError("f.csv", 2, huge, "bad").what(), "f.csv:2: column " + quoted_value(huge) + ": bad");
}

TEST(Ranges, OneMessageNamingTheOptionAndItsRange) {
    EXPECT_NO_THROW(check_range("--demand-scale", 1.0, 0.01, 10));
    try {
        check_range("--demand-scale", 1e6, 0.01, 10);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--demand-scale: expected a number from 0.01 to 10, got 1000000");
        EXPECT_EQ(e.code(), ExitCode::usage);
    }
    try {
        check_range("--seeds", 0LL, 1, 1000);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--seeds: expected a whole number from 1 to 1000, got 0");
    }
    EXPECT_THROW(check_range("--per", std::nan(""), 0, 1), UsageError);
}

TEST(Progress, QuietSilencesProgressButNotWarnings) {
    setenv("CROSSROADS_QUIET", "1", 1);
    testing::internal::CaptureStderr();
    Progress progress("sim", 10, 0);
    progress.update(5);
    progress.finish();
    warn("reconstruct", "dropped 10 vehicles counted under 'Unassigned'");
    std::string err = testing::internal::GetCapturedStderr();
    unsetenv("CROSSROADS_QUIET");
    EXPECT_TRUE(quiet() == false);
    EXPECT_EQ(err, "reconstruct: warning: dropped 10 vehicles counted under 'Unassigned'\n");
}
