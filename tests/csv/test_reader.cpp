#include "csv/reader.hpp"

#include "core/errors.hpp"
#include "format/csv.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace crossroads;
using V = std::vector<std::string>;

namespace {
std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
    auto path = test::scratch_dir("csv-reader") / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}
}  // namespace

TEST(Csv, SplitLineTrimsUnquotesAndLocatesAnOpenQuote) {
    EXPECT_EQ(csv::split_line(" a , \"b,c\" ,\"say \"\"hi\"\"\",,\r", "f.csv", 3),
              (V{"a", "b,c", "say \"hi\"", "", ""}));
    EXPECT_EQ(csv::split_line("", "f.csv", 3), (V{""}));
    try {
        csv::split_line("a,\"b", "f.csv", 7);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "f.csv");
        EXPECT_EQ(e.line(), 7);
    }
}

TEST(Csv, WrittenFieldsSplitBack) {
    format::CsvWriter w({"name", "value"});
    w.row({"Shallowford Rd, Amin Dr", "say \"hi\""});
    std::string text = w.str();
    std::string second = text.substr(text.find('\n') + 1);
    second.pop_back();  // the newline
    EXPECT_EQ(csv::split_line(second, "x.csv", 2), (V{"Shallowford Rd, Amin Dr", "say \"hi\""}));
}

// A BOM, CRLF line ends and blank lines: the records keep their file's line numbers.
TEST(Csv, RecordsSkipBlankLinesAndKeepLineNumbers) {
    auto path = write_file("records.csv", "\xEF\xBB\xBF[Lanes]\r\n\r\nRECORDNAME,INTID\r\n  \r\nUp,\"1\"\r\n");
    csv::Records records(path);
    V fields;
    ASSERT_TRUE(records.next(fields));
    EXPECT_EQ(fields, (V{"[Lanes]"}));
    EXPECT_EQ(records.line(), 1);
    ASSERT_TRUE(records.next(fields));
    EXPECT_EQ(fields, (V{"RECORDNAME", "INTID"}));
    EXPECT_EQ(records.line(), 3);
    ASSERT_TRUE(records.next(fields));
    EXPECT_EQ(fields, (V{"Up", "1"}));
    EXPECT_EQ(records.line(), 5);
    EXPECT_FALSE(records.next(fields));
}

TEST(Csv, FileReadsItsHeaderAndNamesAnEmptyFile) {
    csv::File file(write_file("header.csv", "\n\nSite, Interval Start\nA,07:00\n"));
    EXPECT_EQ(file.header(), (V{"Site", "Interval Start"}));
    EXPECT_EQ(file.header_line(), 3);
    auto columns = csv::match_header(file, {{"interval_start", {"interval_start"}}, {"site", {"site"}}});
    EXPECT_EQ(columns.index, (std::vector<int>{1, 0}));
    V fields;
    ASSERT_TRUE(file.next(fields));
    EXPECT_EQ(file.line(), 4);
    try {
        csv::File empty(write_file("empty.csv", "\n \n"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("empty.csv"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("expected a header line"), std::string::npos);
    }
}

// Two columns that give the same thing: the error is at the header line, on the second column.
TEST(Csv, MatchHeaderRefusesTwoColumnsForOneThing) {
    csv::File file(write_file("twice.csv", "site,intersection\nA,B\n"));
    try {
        csv::match_header(file, {{"site", {"site", "intersection"}}});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 1);
        EXPECT_EQ(e.field(), "intersection");
    }
}
