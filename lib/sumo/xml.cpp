#include "sumo/xml.hpp"

#include "core/output.hpp"

#include <sstream>

namespace crossroads::sumo {

void write_xml(const pugi::xml_document& doc, const std::filesystem::path& path) {
    std::ostringstream text;
    doc.save(text, "    ", pugi::format_default, pugi::encoding_utf8);
    write_file_atomic(path, text.str());
}

}  // namespace crossroads::sumo
