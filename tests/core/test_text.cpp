#include "core/errors.hpp"
#include "core/text.hpp"

#include <gtest/gtest.h>

using namespace crossroads;

TEST(Text, ParsesTimesOfDay) {
    EXPECT_DOUBLE_EQ(*parse_time_of_day("07:15"), 7 * 3600 + 15 * 60);
    EXPECT_DOUBLE_EQ(*parse_time_of_day("24:00"), 86400);
    EXPECT_DOUBLE_EQ(*parse_time_of_day("00:00:30"), 30);
    EXPECT_DOUBLE_EQ(*parse_time_of_day(" 900 "), 900);
    EXPECT_FALSE(parse_time_of_day("7:75"));
    EXPECT_FALSE(parse_time_of_day("25:00"));
    EXPECT_FALSE(parse_time_of_day("abc"));
    EXPECT_EQ(format_time_of_day(27000), "07:30");
    EXPECT_EQ(format_time_of_day(27005), "07:30:05");
}

TEST(Text, StrictNumbers) {
    EXPECT_EQ(*parse_integer("42"), 42);
    EXPECT_EQ(*parse_integer(" -3 "), -3);
    EXPECT_FALSE(parse_integer("4.2"));
    EXPECT_FALSE(parse_integer("12x"));
    EXPECT_FALSE(parse_integer(""));
    EXPECT_DOUBLE_EQ(*parse_double("2.5"), 2.5);
    EXPECT_FALSE(parse_double("nan"));
}

TEST(Text, JoinIsTheInverseOfSplit) {
    EXPECT_EQ(join({"a", "b", "c"}, ", "), "a, b, c");
    EXPECT_EQ(join({}, ","), "");
    EXPECT_EQ(join(split("x y  z", ' '), " "), "x y  z");
}

TEST(Text, LineOfAByteOffset) {
    EXPECT_EQ(line_at("a\nbc\nd", 0), 1);
    EXPECT_EQ(line_at("a\nbc\nd", 2), 2);
    EXPECT_EQ(line_at("a\nbc\nd", 6), 3);
    EXPECT_EQ(line_at("a\nbc\nd", 99), 3);  // clamped to the text
    EXPECT_EQ(line_at("a\nbc\nd", -1), 0);  // unknown
}

TEST(Text, SplitsAndCompares) {
    auto parts = split("a,,b", ',');
    ASSERT_EQ(parts.size(), 3u);
    EXPECT_EQ(parts[1], "");
    EXPECT_TRUE(iequals("Northbound", "NORTHBOUND"));
    EXPECT_EQ(trim("  x y \n"), "x y");
}

TEST(Errors, InputErrorNamesFileLineAndField) {
    InputError e("counts.csv", 17, "count", "expected a non-negative integer, got '-4'");
    EXPECT_STREQ(e.what(), "counts.csv:17: column 'count': expected a non-negative integer, got '-4'");
    EXPECT_EQ(e.code(), ExitCode::input);
    ToolError t("netconvert", 1, {"Error: no edges"});
    EXPECT_EQ(t.code(), ExitCode::external_tool);
    EXPECT_NE(std::string(t.what()).find("exit code 1"), std::string::npos);
    EXPECT_NE(std::string(t.what()).find("Error: no edges"), std::string::npos);
}

TEST(Text, NumbersAreFormattedOneWay) {
    EXPECT_EQ(format_fixed(2.5, 2), "2.50");
    EXPECT_EQ(format_fixed(57599.996, 2), "57600.00");  // printf's rounding, as route files hold departures
    EXPECT_EQ(format_fixed(-0.4, 0), "-0");
    EXPECT_EQ(format_significant(0.25, 2), "0.25");
    EXPECT_EQ(format_significant(1234567, 6), "1.23457e+06");
    EXPECT_EQ(format_percent(0.5, 1), "50.0%");
    EXPECT_EQ(format_percent(0.96875, 2), "96.88%");
    EXPECT_EQ(format_exact(0.1), "0.1");
    EXPECT_EQ(format_exact(30), "30");
    EXPECT_EQ(parse_double(format_exact(1.0 / 3)), 1.0 / 3);  // reads back exactly
}

TEST(Text, EightBitTextBecomesUtf8AndUtf8StaysAsItIs) {
    EXPECT_EQ(as_utf8("Stra\xdf"
                      "e"),
              "Stra\xc3\x9f"
              "e");  // Latin-1 ß
    EXPECT_EQ(as_utf8("Stra\xc3\x9f"
                      "e"),
              "Stra\xc3\x9f"
              "e");                                          // UTF-8 already
    EXPECT_EQ(as_utf8("\xe2\x82\xac 5"), "\xe2\x82\xac 5");  // a three-byte sequence
    EXPECT_EQ(as_utf8("caf\xc3"), "caf\xc3\x83");            // cut short: read as Latin-1
    EXPECT_EQ(as_utf8("\xc0\xaf"), "\xc3\x80\xc2\xaf");      // an overlong form is not UTF-8
    EXPECT_EQ(as_utf8("plain"), "plain");
}
