#include "objects/CornerCoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "core/Mesh.h"
#include "objects/EntropyBytes.h"

namespace mvcs::objects {

namespace {

constexpr uint32_t kWindow = 64;
constexpr uint8_t kFresh = 0, kEscape = kWindow + 1;
enum Mode : uint8_t { kDeltaMode = 0, kEscapeFromPrevious = 1, kEscapeFromNext = 2 };

void write_deltas(ByteWriter& w, std::span<const uint32_t> corners) {
  int64_t prev = 0;
  for (uint32_t v : corners) {
    w.svarint(int64_t(v) - prev);
    prev = v;
  }
}

}  // namespace

void write_corner_vertices(ByteWriter& w, std::span<const uint32_t> corners, CornerCoding coding) {
  if (coding == CornerCoding::Delta) return write_deltas(w, corners);
  // The corner of each vertex's last use: an array where indices are as dense as a real
  // mesh's, a hash map where a block names a few vertices of a large mesh.
  uint32_t largest = 0;
  for (uint32_t v : corners) largest = std::max(largest, v);
  const bool dense = largest < 8 * uint64_t(corners.size()) + 4096;
  std::vector<uint32_t> last_dense(dense ? size_t(largest) + 1 : 0, UINT32_MAX);
  std::unordered_map<uint32_t, uint32_t> last_sparse;
  auto last = [&](uint32_t v) -> uint32_t& { return dense ? last_dense[v] : last_sparse.try_emplace(v, UINT32_MAX).first->second; };
  std::string symbols(corners.size(), char(kFresh));
  ByteWriter from_previous, from_next;
  int64_t next = 0, prev = 0;
  for (uint32_t k = 0; k < corners.size(); ++k) {
    const uint32_t v = corners[k];
    if (int64_t(v) != next) {
      const uint32_t before = last(v);
      if (before != UINT32_MAX && k - before <= kWindow) {
        symbols[k] = char(k - before);
      } else {
        symbols[k] = char(kEscape);
        from_previous.svarint(int64_t(v) - prev);
        from_next.svarint(int64_t(v) - next);
      }
    }
    last(v) = k;
    next = std::max(next, int64_t(v) + 1);
    prev = v;
  }
  ByteWriter deltas;
  write_deltas(deltas, corners);
  const double base = entropy_bytes(symbols);
  const double costs[] = {entropy_bytes(deltas.bytes()), base + entropy_bytes(from_previous.bytes()),
                          base + entropy_bytes(from_next.bytes())};
  const Mode mode = Mode(std::min_element(std::begin(costs), std::end(costs)) - std::begin(costs));
  w.u8(mode);
  if (mode == kDeltaMode) return w.raw(deltas.bytes());
  w.raw(symbols);
  w.raw(mode == kEscapeFromPrevious ? from_previous.bytes() : from_next.bytes());
}

void read_corner_vertices(ByteReader& r, size_t n, CornerCoding coding, std::vector<uint32_t>& out) {
  const size_t first = out.size();
  out.reserve(first + n);
  auto check = [&](int64_t v) {
    if (v < 0 || v >= int64_t(core::kNone)) r.fail("vertex index out of range");
    return uint32_t(v);
  };
  const uint8_t mode = coding == CornerCoding::Delta ? uint8_t(kDeltaMode) : r.u8();
  if (mode == kDeltaMode) {
    int64_t prev = 0;
    for (size_t c = 0; c < n; ++c) out.push_back(uint32_t(prev = check(prev + r.svarint())));
    return;
  }
  if (mode != kEscapeFromPrevious && mode != kEscapeFromNext) r.fail("bad corner coding mode");
  if (n > r.remaining()) r.fail("corner count exceeds the bytes");
  const std::string_view symbols = r.view(n);
  int64_t next = 0, prev = 0;
  for (size_t k = 0; k < n; ++k) {
    const uint8_t s = uint8_t(symbols[k]);
    uint32_t v;
    if (s == kFresh) {
      v = check(next);
    } else if (s <= kWindow) {
      if (s > k) r.fail("corner refers before its block");
      v = out[first + k - s];
    } else if (s == kEscape) {
      v = check((mode == kEscapeFromPrevious ? prev : next) + r.svarint());
    } else {
      r.fail("bad corner symbol");
    }
    out.push_back(v);
    next = std::max(next, int64_t(v) + 1);
    prev = v;
  }
}

}  // namespace mvcs::objects
