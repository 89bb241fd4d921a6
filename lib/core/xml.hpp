#pragma once
// Text for XML: the one escaping routine of every XML and SVG writer.

#include <string>

namespace crossroads {

// Escapes &, <, >, " for XML text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace crossroads
