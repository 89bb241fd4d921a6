#include "core/quote.hpp"

namespace crossroads {

std::string quoted_value(std::string_view text, size_t limit) {
    if (text.size() <= limit) return "'" + std::string(text) + "'";
    size_t cut = limit;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
    return "'" + std::string(text.substr(0, cut)) + "...' (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace crossroads
