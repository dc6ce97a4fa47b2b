// Bytes as lowercase hex: object ids, and the raw bytes of file names that JSON output
// cannot carry as text.
#pragma once

#include <string>
#include <string_view>

namespace mvcs::objects {

// Two lowercase hex digits a byte, in order.
std::string to_hex(std::string_view bytes);

}  // namespace mvcs::objects
