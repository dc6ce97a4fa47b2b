#include "vcs/store/ZstdFrame.h"

#include <memory>

#include <zstd.h>

#include "objects/CorruptObject.h"
#include "vcs/store/Backend.h"

namespace mvcs::vcs {

void append_zstd_frame(std::string& out, std::string_view bytes, int level, bool checksum) {
  const size_t at = out.size();
  out.resize(at + ZSTD_compressBound(bytes.size()));
  std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> ctx(ZSTD_createCCtx(), ZSTD_freeCCtx);
  if (!ctx) throw StorageError("zstd: out of memory");
  ZSTD_CCtx_setParameter(ctx.get(), ZSTD_c_compressionLevel, level);
  ZSTD_CCtx_setParameter(ctx.get(), ZSTD_c_checksumFlag, checksum ? 1 : 0);
  size_t n = ZSTD_compress2(ctx.get(), out.data() + at, out.size() - at, bytes.data(), bytes.size());
  if (ZSTD_isError(n)) throw StorageError(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(at + n);
}

std::string inflate_zstd_frame(std::string_view frame, uint64_t max_bytes, const std::string& what) {
  unsigned long long size = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > max_bytes)
    throw objects::CorruptObject(what + ": bad compressed frame");
  std::string out(size, '\0');
  size_t n = ZSTD_decompress(out.data(), out.size(), frame.data(), frame.size());
  if (ZSTD_isError(n) || n != size) throw objects::CorruptObject(what + ": does not decompress");
  return out;
}

}  // namespace mvcs::vcs
