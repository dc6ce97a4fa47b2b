// The growing byte buffer every mesh writer fills: text and binary appends, no iostreams.
//
// Contract
// - put_double() / put_float() write the shortest text that std::from_chars reads back
//   to the same bits: "nan"/"-nan" (sign kept; payloads are not representable in text),
//   "inf"/"-inf", "-0" for negative zero.
// - put_scalar<T>() writes T's bytes in the requested byte order.
// - take() returns the bytes written so far and leaves the buffer empty.
// - With a sink (core/ByteSink.h), the bytes are handed to it in pieces of about
//   kSinkPiece (longer only for a longer single append) as the buffer fills, and the
//   rest by finish(); view() then holds only what was not handed on yet. Without one,
//   finish() is take().
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/ByteOrder.h"
#include "core/ByteSink.h"
#include "core/layout/NumberStyle.h"

namespace mvcs::core {

class OutputBuffer {
 public:
  static constexpr size_t kSinkPiece = size_t(1) << 21;

  // `sink`, if given, must outlive the buffer.
  explicit OutputBuffer(size_t expected_size = 0, const ByteSink* sink = nullptr) : sink_(sink) {
    if (sink_) expected_size = std::min(expected_size, kSinkPiece);
    buf_.resize(expected_size < 256 ? 256 : expected_size);
  }

  void put(char c) {
    room(1);
    buf_[size_++] = c;
  }
  void put(std::string_view s) {
    room(s.size());
    std::memcpy(buf_.data() + size_, s.data(), s.size());
    size_ += s.size();
  }
  void put_double(double v) {
    room(32);
    char* b = buf_.data() + size_;
    size_ = std::to_chars(b, b + 32, v).ptr - buf_.data();
  }
  // The shortest text from which std::from_chars(float) gives back the same float.
  void put_float(float v) {
    room(32);
    char* b = buf_.data() + size_;
    size_ = std::to_chars(b, b + 32, v).ptr - buf_.data();
  }
  // `v` spelled in `style` (core/layout/NumberStyle.h) when that reads back to `v` (to
  // the float `v` holds, for `float32`), else in the shortest round-trip form: a style
  // never costs a value its bits. After trust_styles(), always in `style`.
  void put_number(double v, const layout::NumberStyle& style, bool float32 = false) {
    if (style.kind == layout::NumberStyle::Kind::Shortest) return float32 ? put_float(float(v)) : put_double(v);
    room(400);
    char* b = buf_.data() + size_;
    size_t n = layout::format(v, style, b);
    if (!check_styles_) {
      size_ += n;
      return;
    }
    bool exact;
    if (float32) {
      float back = 0;
      exact = std::from_chars(b, b + n, back).ec == std::errc() && (back == float(v) || (back != back && v != v)) &&
              std::signbit(back) == std::signbit(v);
    } else {
      double back = 0;
      exact = std::from_chars(b, b + n, back).ec == std::errc() && (back == v || (back != back && v != v)) &&
              std::signbit(back) == std::signbit(v);
    }
    if (!exact) return float32 ? put_float(float(v)) : put_double(v);
    size_ += n;
  }
  // `n` values from `v`, each as put_number() spells it, separated by single spaces.
  void put_numbers(const double* v, size_t n, const layout::NumberStyle& style) {
    for (size_t i = 0; i < n; ++i) {
      if (i) put(' ');
      put_number(v[i], style);
    }
  }
  void put_uint(uint64_t v) {
    room(24);
    char* b = buf_.data() + size_;
    size_ = std::to_chars(b, b + 24, v).ptr - buf_.data();
  }
  void put_int(int64_t v) {
    room(24);
    char* b = buf_.data() + size_;
    size_ = std::to_chars(b, b + 24, v).ptr - buf_.data();
  }
  template <class T>
  void put_scalar(T v, bool big_endian) {
    room(sizeof(T));
    store<T>(buf_.data() + size_, v, big_endian);
    size_ += sizeof(T);
  }
  void put_bytes(const void* p, size_t n) {
    room(n);
    std::memcpy(buf_.data() + size_, p, n);
    size_ += n;
  }

  // The values put_number() writes are known to be spelled in their styles in the file
  // the layout came from (a layout being extracted, or written for the mesh it was
  // extracted from): skip the read-back check, whose fallback that file cannot hold.
  void trust_styles() { check_styles_ = false; }

  size_t size() const { return size_; }
  // The bytes written so far, valid until the next append; clear() forgets them.
  std::string_view view() const { return {buf_.data(), size_}; }
  void clear() { size_ = 0; }

  std::string take() {
    buf_.resize(size_);
    size_ = 0;
    return std::move(buf_);
  }

  // The bytes not handed to the sink yet, handed on now (the result is then empty), or
  // without a sink take().
  std::string finish() {
    if (!sink_) return take();
    if (size_) (*sink_)(view());
    size_ = 0;
    return {};
  }

 private:
  // Growth is geometric, so appends are amortised O(1); resize() zero-fills once per growth.
  // With a sink the buffer is handed on instead, and grows only for a longer append.
  void room(size_t n) {
    if (buf_.size() - size_ >= n) return;
    if (sink_ && size_) {
      (*sink_)(view());
      size_ = 0;
      if (buf_.size() >= n) return;
    }
    buf_.resize(std::max(buf_.size() * 2, size_ + n));
  }

  const ByteSink* sink_ = nullptr;
  std::string buf_;
  size_t size_ = 0;
  bool check_styles_ = true;
};

}  // namespace mvcs::core
