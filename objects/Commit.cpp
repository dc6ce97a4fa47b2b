#include "objects/Commit.h"

#include "objects/SignatureCodec.h"

namespace mvcs::objects {

std::string encode_commit(const Commit& c) {
  ByteWriter w;
  w.u8(1);  // commit format version
  w.id(c.tree);
  w.varint(c.parents.size());
  for (const auto& p : c.parents) w.id(p);
  write_signature(w, c.author);
  write_signature(w, c.committer);
  w.str(c.message);
  w.varint(c.operations.size());
  for (const auto& op : c.operations) {
    w.str(op.op);
    w.str(op.tag);
    w.u8(op.has_camera);
    if (op.has_camera)
      for (double x : op.camera) w.decimal(x);
    w.varint(op.selection.size());
    int64_t prev = 0;
    for (uint32_t s : op.selection) {
      w.svarint(int64_t(s) - prev);
      prev = s;
    }
  }
  return w.take();
}

Commit decode_commit(std::string_view bytes) {
  ByteReader r(bytes, "commit");
  if (r.u8() != 1) r.fail("unknown commit version");
  Commit c;
  c.tree = r.id();
  c.parents.resize(r.count(r.remaining() / ObjectId::kSize));
  for (auto& p : c.parents) p = r.id();
  c.author = read_signature(r);
  c.committer = read_signature(r);
  c.message = r.str();
  c.operations.resize(r.count(r.remaining()));
  for (auto& op : c.operations) {
    op.op = r.str();
    op.tag = r.str();
    op.has_camera = r.u8() != 0;
    if (op.has_camera)
      for (double& x : op.camera) x = r.decimal();
    op.selection.resize(r.count(r.remaining()));
    int64_t prev = 0;
    for (auto& s : op.selection) {
      int64_t v = prev + r.svarint();
      if (v < 0 || v > int64_t(UINT32_MAX)) r.fail("selection index out of range");
      s = uint32_t(v);
      prev = v;
    }
  }
  r.expect_done();
  return c;
}

}  // namespace mvcs::objects
