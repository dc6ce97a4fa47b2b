#include "objects/LayoutCodec.h"

#include "objects/CorruptObject.h"

namespace mvcs::objects {
namespace L = core::layout;

namespace {

constexpr uint8_t kVerbatim = 1;
// Enough for every format's streams, texts and element kinds, far below what a hostile
// object could make us allocate.
constexpr uint64_t kMaxSmall = 1 << 16;

}  // namespace

void encode_layout(ByteWriter& w, const L::FileLayout& l) {
  w.u8(l.verbatim ? kVerbatim : 0);
  if (l.verbatim) {
    w.str(l.literals.empty() ? std::string_view() : std::string_view(l.literals[0]));
    return;
  }
  w.str(l.eol);
  w.varint(l.styles.size());
  for (const L::NumberStyle& s : l.styles) {
    w.u8(uint8_t(s.kind));
    w.u8(s.precision);
    w.u8(s.exponent_digits);
  }
  w.varint(l.texts.size());
  for (const std::string& t : l.texts) w.str(t);
  w.varint(l.literals.size());
  for (const std::string& t : l.literals) w.str(t);
  w.varint(l.items.size());
  for (const L::Item& it : l.items) {
    w.u8(uint8_t(it.kind));
    if (it.kind == L::Item::Kind::Literal) {
      w.varint(it.value);
    } else {
      w.u8(it.element);
      w.varint(it.value == L::kRest ? 0 : uint64_t(it.value) + 1);
    }
  }
  w.varint(l.exceptions.size());
  uint8_t element = 0;
  uint64_t next = 0;  // per element: the index after the previous exception's
  for (const L::Exception& e : l.exceptions) {
    if (e.element != element) element = e.element, next = 0;
    w.u8(e.element);
    w.varint(e.index - next);
    w.varint(e.literal);
    next = uint64_t(e.index) + 1;
  }
  w.varint(l.strips.size());
  int64_t prev = 0;
  for (int64_t v : l.strips) {
    w.svarint(v - prev);
    prev = v;
  }
}

L::FileLayout decode_layout(ByteReader& r) {
  L::FileLayout l;
  uint8_t flags = r.u8();
  if (flags & ~kVerbatim) throw CorruptObject("layout: unknown flags");
  if (flags & kVerbatim) {
    l.verbatim = true;
    l.items.push_back({L::Item::Kind::Literal, 0, 0});
    l.literals.push_back(r.str());
    return l;
  }
  l.eol = r.str();
  l.styles.resize(r.count(kMaxSmall));
  for (L::NumberStyle& s : l.styles) {
    uint8_t kind = r.u8();
    if (kind > uint8_t(L::NumberStyle::Kind::General)) throw CorruptObject("layout: unknown number style");
    s.kind = L::NumberStyle::Kind(kind);
    s.precision = r.u8();
    s.exponent_digits = r.u8();
    if (s.precision > 60 || s.exponent_digits > 8) throw CorruptObject("layout: number style out of range");
  }
  l.texts.resize(r.count(kMaxSmall));
  for (std::string& t : l.texts) t = r.str();
  l.literals.resize(r.count(r.remaining()));
  for (std::string& t : l.literals) t = r.str();
  l.items.resize(r.count(r.remaining()));
  for (L::Item& it : l.items) {
    uint8_t kind = r.u8();
    if (kind > uint8_t(L::Item::Kind::Elements)) throw CorruptObject("layout: unknown item kind");
    it.kind = L::Item::Kind(kind);
    if (it.kind == L::Item::Kind::Literal) {
      uint64_t v = r.varint();
      if (v >= l.literals.size()) throw CorruptObject("layout: literal out of range");
      it.value = uint32_t(v);
    } else {
      it.element = r.u8();
      uint64_t v = r.varint();
      if (v > 0xFFFFFFFFull) throw CorruptObject("layout: run too long");
      it.value = v == 0 ? L::kRest : uint32_t(v - 1);
    }
  }
  l.exceptions.resize(r.count(r.remaining()));
  uint8_t element = 0;
  uint64_t next = 0;
  for (L::Exception& e : l.exceptions) {
    e.element = r.u8();
    if (e.element < element) throw CorruptObject("layout: exceptions out of order");
    if (e.element != element) element = e.element, next = 0;
    uint64_t index = next + r.varint();
    if (index > 0xFFFFFFFFull) throw CorruptObject("layout: exception index out of range");
    e.index = uint32_t(index);
    e.literal = uint32_t(r.varint());
    if (e.literal >= l.literals.size()) throw CorruptObject("layout: exception literal out of range");
    next = index + 1;
  }
  l.strips.resize(r.count(r.remaining()));
  int64_t prev = 0;
  for (int64_t& v : l.strips) v = prev += r.svarint();
  return l;
}

}  // namespace mvcs::objects
