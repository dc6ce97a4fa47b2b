#include "objects/Tag.h"

#include "objects/SignatureCodec.h"

namespace mvcs::objects {

std::string encode_tag(const Tag& t) {
  ByteWriter w;
  w.u8(1);  // tag format version
  w.id(t.object);
  w.u8(uint8_t(t.type));
  w.str(t.name);
  write_signature(w, t.tagger);
  w.str(t.message);
  return w.take();
}

Tag decode_tag(std::string_view bytes) {
  ByteReader r(bytes, "tag");
  if (r.u8() != 1) r.fail("unknown tag version");
  Tag t;
  t.object = r.id();
  auto type = type_from_byte(r.u8());
  if (!type) r.fail("bad tagged object type");
  t.type = *type;
  t.name = r.str();
  t.tagger = read_signature(r);
  t.message = r.str();
  r.expect_done();
  return t;
}

}  // namespace mvcs::objects
