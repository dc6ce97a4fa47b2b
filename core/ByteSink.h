// Where a writer's bytes go as they are made (core::write_mesh() with a sink).
//
// Called with consecutive pieces of the output, in order, none empty; a piece is valid
// only during the call. A sink that throws stops the writer: the exception propagates
// to the writer's caller, and the pieces already given are all that was written.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace mvcs::core {

using ByteSink = std::function<void(std::string_view piece)>;

// For a writer that made its output whole: `bytes` handed to `sink` if there is one (the
// result is then empty), else returned.
inline std::string hand_on(std::string bytes, const ByteSink* sink) {
  if (!sink) return bytes;
  if (!bytes.empty()) (*sink)(bytes);
  return {};
}

}  // namespace mvcs::core
