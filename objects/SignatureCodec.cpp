#include "objects/SignatureCodec.h"

namespace mvcs::objects {

void write_signature(ByteWriter& w, const Signature& s) {
  w.str(s.name);
  w.str(s.email);
  w.svarint(s.time);
  w.svarint(s.tz_minutes);
}

Signature read_signature(ByteReader& r) {
  Signature s;
  s.name = r.str();
  s.email = r.str();
  s.time = r.svarint();
  int64_t tz = r.svarint();
  if (tz < -24 * 60 || tz > 24 * 60) r.fail("time zone out of range");
  s.tz_minutes = int32_t(tz);
  return s;
}

}  // namespace mvcs::objects
