#pragma once
// Writing the XML files SUMO's programs read (the pack's routes, signal programs and
// configurations, netconvert's patch files, jtrrouter's flows and turn ratios, duarouter's trips)
// through pugixml, so that attribute values are escaped and elements nested by one library
// instead of by hand in each writer.
#include <pugixml.hpp>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

namespace crossroads::sumo {

// Writes `doc` to `path` atomically: the UTF-8 declaration, then one element a line indented four
// spaces a level, an empty element closed by "/>" (the layout of SUMO's own files, and of
// XmlWriter's).
void write_xml(const pugi::xml_document& doc, const std::filesystem::path& path);

using Attributes = std::initializer_list<std::pair<const char*, std::string>>;

// Appends each (name, value) to `node` in order, and returns `node`.
pugi::xml_node append_attributes(pugi::xml_node node, Attributes attributes);
// A new child `name` of `parent` with `attributes`.
pugi::xml_node append_element(pugi::xml_node parent, const char* name, Attributes attributes = {});

// Elements kept from one file to be written into another (a route file's vTypes, flows and
// trips, which the calibration loop writes again around the vehicles it refits), held as pugixml
// nodes in a document of their own. A copy is deep: each copy owns its nodes.
class XmlElements {
public:
    XmlElements() = default;
    XmlElements(const XmlElements& other);
    XmlElements& operator=(const XmlElements& other);
    XmlElements(XmlElements&&) noexcept = default;
    XmlElements& operator=(XmlElements&&) noexcept = default;

    // A new element `name` after every one kept.
    pugi::xml_node add(const char* name, Attributes attributes = {});
    // A copy of `node` (with its children) after every one kept.
    pugi::xml_node add_copy(const pugi::xml_node& node);
    // Copies of every element of `other`, in their order, before every one kept.
    void prepend(const XmlElements& other);

    // The kept elements, in order.
    pugi::xml_object_range<pugi::xml_node_iterator> nodes() const;
    size_t size() const;

private:
    pugi::xml_node root();
    std::unique_ptr<pugi::xml_document> m_doc;  // made with the first element: an empty set allocates nothing
};

// A SUMO XML file written one top-level element at a time: the declaration, a comment, the root
// element and, inside it, every element printed by pugixml as soon as the next one starts. Only
// one element is held as a document, so a day's route file (tens of thousands of vehicles) is
// never a DOM in memory; its text is, as it always was before the atomic write.
//
//   XmlWriter xml("routes", "written by ...");
//   pugi::xml_node v = xml.add("vehicle");
//   v.append_attribute("id") = "v0";
//   xml.write(path);
class XmlWriter {
public:
    // `comment` (when not empty) goes between the declaration and the root, as <!-- comment -->.
    explicit XmlWriter(std::string root, const std::string& comment = {});
    XmlWriter(const XmlWriter&) = delete;
    XmlWriter& operator=(const XmlWriter&) = delete;

    // A new element inside the root, after every one added before; fill it before the next add.
    pugi::xml_node add(const char* name, Attributes attributes = {});
    // `node` (an element of another document, with its children) printed inside the root.
    void add_element(const pugi::xml_node& node);
    // A comment inside the root, after every element added before.
    void add_comment(const std::string& text);

    // The whole file; nothing can be added after it.
    std::string text();
    // text() written to `path` atomically.
    void write(const std::filesystem::path& path);

private:
    void flush();

    std::string m_root;
    std::ostringstream m_out;
    pugi::xml_document m_pending;  // the element (or comment) not printed yet
    bool m_closed = false;
};

}  // namespace crossroads::sumo
