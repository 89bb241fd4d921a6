#pragma once
// Writing the XML files SUMO's programs read (jtrrouter's flows and turn ratios, duarouter's
// trips) from a pugixml document, so that attribute values are escaped and elements nested by
// one library instead of by hand in each writer.
#include <pugixml.hpp>

#include <filesystem>

namespace crossroads::sumo {

// Writes `doc` (indented four spaces, UTF-8 with its declaration) to `path` atomically.
void write_xml(const pugi::xml_document& doc, const std::filesystem::path& path);

}  // namespace crossroads::sumo
