// One xz stream (LZMA2, CRC32), as gc's pack blocks hold them (docs/format.md, "Packs").
//
// A block is written once per gc and read whole, so it takes the denser and slower
// codec: LZMA2 at preset 9 with a 1 MiB dictionary (a block is at most 256 KB; a larger
// dictionary would only cost memory: about 11 MB to encode, 1 MB to decode).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mvcs::vcs {

// Appends to `out` one xz stream of `bytes`. Raises StorageError if liblzma fails.
void append_xz_stream(std::string& out, std::string_view bytes);

// The content of one xz stream that must hold exactly `size` bytes. Raises
// objects::CorruptObject("WHAT: ...") when it does not decode to exactly that (its CRC32
// included) or has bytes after its end.
std::string inflate_xz_stream(std::string_view stream, uint64_t size, const std::string& what);

}  // namespace mvcs::vcs
