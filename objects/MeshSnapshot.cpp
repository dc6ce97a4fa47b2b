#include "objects/MeshSnapshot.h"

#include "core/MeshCheck.h"
#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "objects/MeshRecordCodec.h"

namespace mvcs::objects {

std::string encode_snapshot(const core::Mesh& m) {
  ByteWriter w;
  w.bytes().reserve(m.positions.size() * 4 + m.corner_vertices.size() * 2 + 256);
  MeshRecordCodec::write_header(w, m);
  MeshRecordCodec::write_vertices(w, m, {});
  MeshRecordCodec::write_texcoords(w, m, {});
  MeshRecordCodec::write_normals(w, m, {});
  MeshRecordCodec::write_faces(w, m, {}, MeshRecordCodec::fields_of(m));
  return w.take();
}

core::Mesh decode_snapshot(std::string_view bytes) {
  ByteReader r(bytes, "mesh snapshot");
  core::Mesh m;
  TableCounts c = MeshRecordCodec::read_header(r, m);
  MeshRecordCodec::read_vertices(r, m, c.vertices);
  MeshRecordCodec::read_texcoords(r, m, c.texcoords);
  MeshRecordCodec::read_normals(r, m, c.normals);
  MeshRecordCodec::read_faces(r, m, c.faces, c);
  r.expect_done();
  if (m.corner_count() != c.corners) r.fail("corner count differs from the header");
  if (std::string p = core::mesh_problem(m); !p.empty()) r.fail(p);
  return m;
}

ObjectId mesh_content_id(const core::Mesh& mesh) {
  return hash_object(ObjectType::MeshSnapshot, encode_snapshot(mesh));
}

}  // namespace mvcs::objects
