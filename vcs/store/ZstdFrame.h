// One zstd frame, as every compressed value of the store holds it (docs/format.md):
// loose objects, pack blocks, packed reflog entries.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mvcs::vcs {

// Appends to `out` one frame of `bytes` at `level`, with its content size and, when
// `checksum`, zstd's checksum of the content. Raises StorageError if zstd fails.
void append_zstd_frame(std::string& out, std::string_view bytes, int level, bool checksum = false);

// The content of one frame. Raises objects::CorruptObject("WHAT: ...") when the frame
// does not state its size, states more than `max_bytes`, or does not inflate to it
// (a wrong checksum included).
std::string inflate_zstd_frame(std::string_view frame, uint64_t max_bytes, const std::string& what);

}  // namespace mvcs::vcs
