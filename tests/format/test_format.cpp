#include "core/xml.hpp"
#include "format/csv.hpp"
#include "format/svg.hpp"

#include "core/errors.hpp"

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <algorithm>

using namespace crossroads;
using namespace crossroads::format;

TEST(Csv, QuotesOnlyWhatNeedsIt) {
    EXPECT_EQ(csv_field("plain"), "plain");
    EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
    EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    CsvWriter w({"a", "b"});
    w.row({"1", "x,y"});
    EXPECT_EQ(w.str(), "a,b\n1,\"x,y\"\n");
}

TEST(Csv, NumbersLoseTrailingZeros) {
    EXPECT_EQ(csv_number(2.5), "2.5");
    EXPECT_EQ(csv_number(3.0), "3");
    EXPECT_EQ(csv_number(1.23456, 2), "1.23");
    EXPECT_EQ(csv_number(-0.0001, 2), "0");
}

namespace {
pugi::xml_document parse_svg(const std::string& svg) {
    pugi::xml_document doc;
    auto result = doc.load_string(svg.c_str());
    EXPECT_TRUE(result) << result.description();
    return doc;
}
}  // namespace

TEST(Svg, ScatterIsWellFormedWithOnePointEachAndTheIdentityLine) {
    std::vector<ScatterPoint> points{{10, 12, "a <1>"}, {50, 40, "b & c"}, {0, 3, "d"}};
    ScatterOptions options;
    options.title = "simulated vs observed";
    auto doc = parse_svg(svg_scatter(points, options));
    EXPECT_EQ(doc.select_nodes("//circle[@class='point']").size(), 3u);
    EXPECT_EQ(doc.select_nodes("//line[@class='identity']").size(), 1u);
    EXPECT_STREQ(doc.select_node("//circle[@class='point']/title").node().text().get(), "a <1>");
    // y = x runs from the origin corner to the opposite corner: equal data ranges on both axes
    auto identity = doc.select_node("//line[@class='identity']").node();
    double x1 = identity.attribute("x1").as_double(), x2 = identity.attribute("x2").as_double();
    double y1 = identity.attribute("y1").as_double(), y2 = identity.attribute("y2").as_double();
    EXPECT_GT(x2, x1);
    EXPECT_LT(y2, y1);  // SVG y grows downwards
}

TEST(Svg, LinesDrawOnePolylinePerSeries) {
    std::vector<Series> series{{"tl", {0, 0.5, 1}, {10, 9, 8}}, {"go", {0, 0.5, 1}, {12, 5, 1}}};
    LineOptions options;
    auto doc = parse_svg(svg_lines(series, options));
    EXPECT_EQ(doc.select_nodes("//polyline[@class='series']").size(), 2u);
    std::string points = doc.select_node("//polyline[@class='series']").node().attribute("points").as_string();
    EXPECT_EQ(std::count(points.begin(), points.end(), ','), 3);  // three x,y pairs
}

TEST(Html, PageEscapesItsTitle) {
    std::string page = html_page("A & B", "<p>x</p>");
    EXPECT_NE(page.find("<title>A &amp; B</title>"), std::string::npos);
    EXPECT_NE(page.find("<p>x</p>"), std::string::npos);
    EXPECT_EQ(xml_escape("<\"&>"), "&lt;&quot;&amp;&gt;");
}
