// The XML a SUMO program reads: written whole, escaped by pugixml, read back as written.
#include "sumo/xml.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <iterator>
#include <string>
#include <vector>

using namespace crossroads;

TEST(Xml, WritesADocumentThatReadsBackWithItsValues) {
    auto dir = test::scratch_dir("sumo-xml");
    pugi::xml_document doc;
    pugi::xml_node trip = doc.append_child("routes").append_child("trip");
    trip.append_attribute("id") = "a<&>\"b";
    trip.append_attribute("from") = "-159592257#2";
    sumo::write_xml(doc, dir / "trips.xml");
    const std::string text = read_file(dir / "trips.xml");
    EXPECT_EQ(text.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n", 0), 0u) << text;
    EXPECT_NE(text.find("\n    <trip "), std::string::npos) << text;
    EXPECT_NE(text.find("a&lt;&amp;>&quot;b"), std::string::npos) << text;  // ">" needs no escape
    pugi::xml_document back;
    ASSERT_TRUE(back.load_file((dir / "trips.xml").c_str()));
    EXPECT_STREQ(back.child("routes").child("trip").attribute("id").as_string(), "a<&>\"b");
    EXPECT_STREQ(back.child("routes").child("trip").attribute("from").as_string(), "-159592257#2");
}

TEST(XmlWriter, WritesElementsInOrderWithTheDeclarationAndComment) {
    sumo::XmlWriter xml("routes", "made by a test -- with a dash pair");
    pugi::xml_node route = xml.add("route", {{"id", "r<1>"}, {"edges", "a b"}});
    EXPECT_STREQ(route.attribute("edges").as_string(), "a b");
    xml.add_comment("between");
    pugi::xml_node logic = xml.add("tlLogic", {{"id", "J"}});
    sumo::append_element(logic, "phase", {{"duration", "31"}, {"state", "Gr"}});
    const std::string text = xml.text();
    EXPECT_EQ(text,
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<!-- made by a test - - with a dash pair -->\n"  // "--" may not appear in a comment
              "<routes>\n"
              "    <route id=\"r&lt;1>\" edges=\"a b\"/>\n"
              "    <!-- between -->\n"
              "    <tlLogic id=\"J\">\n"
              "        <phase duration=\"31\" state=\"Gr\"/>\n"
              "    </tlLogic>\n"
              "</routes>\n");
    EXPECT_EQ(xml.text(), text);  // taken twice, the same
    EXPECT_THROW(xml.add("vehicle"), Error);
}

TEST(XmlWriter, PrintsAnElementOfAnotherDocumentAndReadsBack) {
    pugi::xml_document source;
    ASSERT_TRUE(
        source.load_string("<routes><vehicle id=\"v&amp;0\" depart=\"1.00\"><param key=\"k\" value=\"v\"/>"
                           "</vehicle></routes>"));
    sumo::XmlWriter xml("routes");
    xml.add_element(source.child("routes").child("vehicle"));
    EXPECT_EQ(xml.text(),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n"
              "    <vehicle id=\"v&amp;0\" depart=\"1.00\">\n"
              "        <param key=\"k\" value=\"v\"/>\n"
              "    </vehicle>\n</routes>\n");
    auto dir = test::scratch_dir("sumo-xml-writer");
    xml.write(dir / "r.rou.xml");
    pugi::xml_document back;
    ASSERT_TRUE(back.load_file((dir / "r.rou.xml").c_str()));
    pugi::xml_node vehicle = back.child("routes").child("vehicle");
    EXPECT_STREQ(vehicle.attribute("id").as_string(), "v&0");
    EXPECT_STREQ(vehicle.child("param").attribute("value").as_string(), "v");
}

TEST(XmlElements, KeepsCopiesInOrderAndCopiesDeeply) {
    pugi::xml_document source;
    ASSERT_TRUE(
        source.load_string("<routes><flow id=\"f\" number=\"3\"><param key=\"k\" value=\"v\"/></flow>"
                           "<trip id=\"t\"/></routes>"));
    sumo::XmlElements kept;
    for (pugi::xml_node node : source.child("routes").children()) kept.add_copy(node);
    source.reset();  // the copies are the kept elements' own
    sumo::XmlElements types;
    types.add("vType", {{"id", "a"}});
    types.add("vType", {{"id", "b"}});
    kept.prepend(types);
    std::vector<std::string> order;
    for (pugi::xml_node node : kept.nodes())
        order.push_back(std::string(node.name()) + ":" + node.attribute("id").value());
    EXPECT_EQ(order, (std::vector<std::string>{"vType:a", "vType:b", "flow:f", "trip:t"}));
    sumo::XmlElements copy = kept;
    copy.add("vType", {{"id", "c"}});
    copy.nodes().begin()->attribute("id") = "changed";
    EXPECT_EQ(kept.size(), 4u);
    EXPECT_EQ(copy.size(), 5u);
    EXPECT_STREQ(kept.nodes().begin()->attribute("id").value(), "a");
    EXPECT_STREQ(std::next(kept.nodes().begin(), 2)->child("param").attribute("value").value(), "v");
    copy = kept;
    EXPECT_EQ(copy.size(), 4u);
    sumo::XmlElements empty;
    kept.prepend(empty);
    EXPECT_EQ(kept.size(), 4u);
    empty.prepend(types);
    EXPECT_EQ(empty.size(), 2u);
}
