#include "vcs/store/XzStream.h"

#include <lzma.h>

#include "objects/CorruptObject.h"
#include "vcs/store/Backend.h"

namespace mvcs::vcs {

void append_xz_stream(std::string& out, std::string_view bytes) {
  lzma_options_lzma options;
  if (lzma_lzma_preset(&options, 9)) throw StorageError("liblzma: preset 9 is not supported");
  options.dict_size = 1u << 20;
  lzma_filter filters[] = {{LZMA_FILTER_LZMA2, &options}, {LZMA_VLI_UNKNOWN, nullptr}};
  const size_t at = out.size();
  out.resize(at + lzma_stream_buffer_bound(bytes.size()));
  size_t pos = at;
  lzma_ret rc = lzma_stream_buffer_encode(filters, LZMA_CHECK_CRC32, nullptr,
                                          reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                          reinterpret_cast<uint8_t*>(out.data()), &pos, out.size());
  if (rc != LZMA_OK) throw StorageError("liblzma: encoding failed (" + std::to_string(int(rc)) + ")");
  out.resize(pos);
}

std::string inflate_xz_stream(std::string_view stream, uint64_t size, const std::string& what) {
  std::string out(size, '\0');
  uint64_t memory = uint64_t(64) << 20;  // a block's decoder needs about 1 MB
  size_t in_pos = 0, out_pos = 0;
  lzma_ret rc = lzma_stream_buffer_decode(&memory, 0, nullptr, reinterpret_cast<const uint8_t*>(stream.data()),
                                          &in_pos, stream.size(), reinterpret_cast<uint8_t*>(out.data()), &out_pos,
                                          out.size());
  if (rc != LZMA_OK || out_pos != size || in_pos != stream.size())
    throw objects::CorruptObject(what + ": does not decompress");
  return out;
}

}  // namespace mvcs::vcs
