// The XML a SUMO program reads: written whole, escaped by pugixml, read back as written.
#include "sumo/xml.hpp"

#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;

TEST(Xml, WritesADocumentThatReadsBackWithItsValues) {
    auto dir = test::scratch_dir("sumo-xml");
    pugi::xml_document doc;
    pugi::xml_node trip = doc.append_child("routes").append_child("trip");
    trip.append_attribute("id") = "a<&>\"b";
    trip.append_attribute("from") = "-159592257#2";
    sumo::write_xml(doc, dir / "trips.xml");
    const std::string text = read_file(dir / "trips.xml");
    EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>", 0), 0u) << text;
    EXPECT_NE(text.find("\n    <trip "), std::string::npos) << text;
    EXPECT_NE(text.find("a&lt;&amp;>&quot;b"), std::string::npos) << text;  // ">" needs no escape
    pugi::xml_document back;
    ASSERT_TRUE(back.load_file((dir / "trips.xml").c_str()));
    EXPECT_STREQ(back.child("routes").child("trip").attribute("id").as_string(), "a<&>\"b");
    EXPECT_STREQ(back.child("routes").child("trip").attribute("from").as_string(), "-159592257#2");
}
