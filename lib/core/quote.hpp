#pragma once
// Values quoted in messages.
#include <cstddef>
#include <string>
#include <string_view>

namespace crossroads {

// `text` for a message: in single quotes, and cut to `limit` bytes (at a UTF-8 character
// boundary) with "..." and the full length when longer, so a 1 MB field is never echoed whole.
std::string quoted_value(std::string_view text, size_t limit = 60);

}  // namespace crossroads
