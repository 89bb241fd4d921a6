#include "sumo/xml.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"

#include <iterator>

namespace crossroads::sumo {

namespace {
constexpr const char* declaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

// Prints `node` at `depth` as SUMO writes its own files: four spaces a level, one element a line,
// an empty element closed by "/>". pugixml's indented format writes " />" and its raw format puts
// a whole subtree on one line; so every tag is printed raw (pugixml escapes the values) and the
// lines are laid out here.
void print(const pugi::xml_node& node, std::ostream& out, unsigned depth) {
    const std::string pad(4 * depth, ' ');
    bool nested = node.type() == pugi::node_element && node.first_child();
    for (pugi::xml_node child : node.children())
        if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) nested = false;  // text: one line
    if (!nested) {
        out << pad;
        node.print(out, "", pugi::format_raw);
        out << "\n";
        return;
    }
    pugi::xml_document start;  // the element without its children: "<name a=\"v\"/>"
    pugi::xml_node alone = start.append_child(node.name());
    for (pugi::xml_attribute a : node.attributes()) alone.append_copy(a);
    std::ostringstream tag;
    alone.print(tag, "", pugi::format_raw);
    std::string text = tag.str();
    out << pad << text.substr(0, text.size() - 2) << ">\n";
    for (pugi::xml_node child : node.children()) print(child, out, depth + 1);
    out << pad << "</" << node.name() << ">\n";
}
}  // namespace

void write_xml(const pugi::xml_document& doc, const std::filesystem::path& path) {
    std::ostringstream text;
    text << declaration;
    for (pugi::xml_node node : doc.children())
        if (node.type() != pugi::node_declaration) print(node, text, 0);
    write_file_atomic(path, text.str());
}

pugi::xml_node append_attributes(pugi::xml_node node, Attributes attributes) {
    for (const auto& [name, value] : attributes) node.append_attribute(name) = value.c_str();
    return node;
}

pugi::xml_node append_element(pugi::xml_node parent, const char* name, Attributes attributes) {
    return append_attributes(parent.append_child(name), attributes);
}

XmlElements::XmlElements(const XmlElements& other) {
    for (pugi::xml_node node : other.nodes()) add_copy(node);
}

XmlElements& XmlElements::operator=(const XmlElements& other) {
    if (this != &other) {
        XmlElements copy(other);
        *this = std::move(copy);
    }
    return *this;
}

pugi::xml_node XmlElements::root() {
    if (!m_doc) {
        m_doc = std::make_unique<pugi::xml_document>();
        m_doc->append_child("kept");
    }
    return m_doc->first_child();
}

pugi::xml_node XmlElements::add(const char* name, Attributes attributes) {
    return append_element(root(), name, attributes);
}

pugi::xml_node XmlElements::add_copy(const pugi::xml_node& node) {
    return root().append_copy(node);
}

void XmlElements::prepend(const XmlElements& other) {
    if (other.size() == 0) return;
    pugi::xml_node into = root();
    pugi::xml_node first = into.first_child();
    for (pugi::xml_node node : other.nodes()) first ? into.insert_copy_before(node, first) : into.append_copy(node);
}

pugi::xml_object_range<pugi::xml_node_iterator> XmlElements::nodes() const {
    return m_doc ? m_doc->first_child().children() : pugi::xml_node().children();
}

size_t XmlElements::size() const {
    auto range = nodes();
    return static_cast<size_t>(std::distance(range.begin(), range.end()));
}

XmlWriter::XmlWriter(std::string root, const std::string& comment) : m_root(std::move(root)) {
    m_out << declaration;
    if (!comment.empty()) {
        pugi::xml_document doc;
        doc.append_child(pugi::node_comment).set_value((" " + comment + " ").c_str());
        print(doc.first_child(), m_out, 0);
    }
    m_out << "<" << m_root << ">\n";
}

void XmlWriter::flush() {
    if (m_closed) throw Error("XmlWriter: an element added to <" + m_root + "> after its text was taken");
    if (pugi::xml_node node = m_pending.first_child()) print(node, m_out, 1);
    m_pending.reset();
}

pugi::xml_node XmlWriter::add(const char* name, Attributes attributes) {
    flush();
    return append_element(m_pending, name, attributes);
}

void XmlWriter::add_element(const pugi::xml_node& node) {
    flush();
    print(node, m_out, 1);
}

void XmlWriter::add_comment(const std::string& text) {
    flush();
    m_pending.append_child(pugi::node_comment).set_value((" " + text + " ").c_str());
}

std::string XmlWriter::text() {
    if (!m_closed) {
        flush();
        m_out << "</" << m_root << ">\n";
        m_closed = true;
    }
    return m_out.str();
}

void XmlWriter::write(const std::filesystem::path& path) {
    write_file_atomic(path, text());
}

}  // namespace crossroads::sumo
