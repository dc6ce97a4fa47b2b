#include "objects/MeshDelta.h"

#include <algorithm>
#include <tuple>

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/CorruptObject.h"
#include "objects/DeltaChain.h"
#include "objects/LayoutCodec.h"
#include "objects/MeshRecords.h"
#include "objects/PositionPrediction.h"
#include "objects/RecordCopy.h"

namespace mvcs::objects {
using core::kNone;
using core::Mesh;

namespace {

constexpr uint32_t kUnmatched = UINT32_MAX;

std::vector<Run> runs_of(const std::vector<uint32_t>& match) {
  std::vector<Run> runs;
  for (size_t c = 0; c < match.size(); ++c) {
    bool added = match[c] == kUnmatched;
    if (!runs.empty()) {
      Run& r = runs.back();
      if (added && r.added) { ++r.length; continue; }
      if (!added && !r.added && match[c] == r.parent_start + r.length) { ++r.length; continue; }
    }
    runs.push_back(Run{1, added, added ? 0 : match[c]});
  }
  return runs;
}

std::vector<uint32_t> added_indices(const std::vector<uint32_t>& match) {
  std::vector<uint32_t> out;
  for (uint32_t c = 0; c < match.size(); ++c)
    if (match[c] == kUnmatched) out.push_back(c);
  return out;
}

uint32_t mapped(const std::vector<uint32_t>& idx, size_t c, const std::vector<uint32_t>& map) {
  if (idx.empty()) return kNone;
  uint32_t i = idx[c];
  return i == kNone ? kNone : map[i];
}

// Whether copying parent face p by the maps gives exactly child face c.
bool copies_exactly(const Mesh& parent, uint32_t p, const Mesh& child, uint32_t c,
                    const std::vector<uint32_t>& vmap, const std::vector<uint32_t>& tmap,
                    const std::vector<uint32_t>& nmap) {
  uint32_t n = parent.face_size(p);
  if (n != child.face_size(c)) return false;
  uint32_t po = parent.face_offsets[p], co = child.face_offsets[c];
  for (uint32_t k = 0; k < n; ++k) {
    if (vmap[parent.corner_vertices[po + k]] != child.corner_vertices[co + k]) return false;
    uint32_t ct = child.corner_texcoords.empty() ? kNone : child.corner_texcoords[co + k];
    uint32_t cn = child.corner_normals.empty() ? kNone : child.corner_normals[co + k];
    if (mapped(parent.corner_texcoords, po + k, tmap) != ct) return false;
    if (mapped(parent.corner_normals, po + k, nmap) != cn) return false;
  }
  return true;
}

// Matching only makes sense where records of both meshes have the same layout, and
// costs nothing where one side is empty (a first version).
// Records still in place are recognised by a direct comparison; only the others are hashed.
std::vector<uint32_t> match_table(bool comparable, const Mesh& parent, const Mesh& child, size_t parent_count,
                                  size_t child_count, RecordKey (*key)(const Mesh&, size_t),
                                  bool (*same)(const Mesh&, size_t, const Mesh&, size_t)) {
  if (!comparable || parent_count == 0 || child_count == 0) return std::vector<uint32_t>(child_count, kUnmatched);
  return match_records(
      parent_count, child_count, [&](uint32_t c, uint32_t p) { return same(child, c, parent, p); },
      [&](uint32_t p) { return key(parent, p); }, [&](uint32_t c) { return key(child, c); });
}

void write_runs(ByteWriter& w, const std::vector<Run>& runs) {
  w.varint(runs.size());
  int64_t expected = 0;
  for (const Run& r : runs) {
    w.varint((uint64_t(r.length) << 1) | r.added);
    if (!r.added) {
      w.svarint(int64_t(r.parent_start) - expected);
      expected = int64_t(r.parent_start) + r.length;
    }
  }
}

std::vector<Run> read_runs(ByteReader& r, uint64_t child_count) {
  std::vector<Run> runs(r.count(std::min<uint64_t>(child_count, r.remaining())));
  int64_t expected = 0;
  uint64_t total = 0;
  for (Run& run : runs) {
    uint64_t v = r.varint();
    run.added = v & 1;
    if ((v >> 1) == 0 || (v >> 1) > child_count) r.fail("bad run length");
    run.length = uint32_t(v >> 1);
    total += run.length;
    if (!run.added) {
      int64_t start = expected + r.svarint();
      if (start < 0 || start > int64_t(UINT32_MAX)) r.fail("bad run start");
      run.parent_start = uint32_t(start);
      expected = start + run.length;
    }
  }
  if (total != child_count) r.fail("runs do not cover the table");
  return runs;
}

// kCornerWindow: the new faces' corner vertices use CornerCoding::Window (mvcs writes
// it on every delta; deltas without it were written before it existed).
// kPredictedPositions: the new vertices' positions follow the face block as predicted
// positions (objects/PositionPrediction.h); only in a delta without base.
constexpr uint8_t kHasBase = 1, kHasLayout = 2, kCornerWindow = 4, kPredictedPositions = 8;

void write_prefix(ByteWriter& w, const MeshDelta& d, bool predicted_positions) {
  w.u8((d.base ? kHasBase : 0) | (d.layout_ref != LayoutRef::Canonical ? kHasLayout : 0) | kCornerWindow |
       (predicted_positions ? kPredictedPositions : 0));
  if (d.base) w.id(*d.base);
  w.id(d.result);
  w.varint(d.depth);
  w.varint(d.faces_added);
  w.varint(d.faces_deleted);
  w.varint(d.parent.vertices);
  w.varint(d.parent.texcoords);
  w.varint(d.parent.normals);
  w.varint(d.parent.faces);
  if (d.layout_ref == LayoutRef::Canonical) return;
  // Length-prefixed, so readers of the prefix skip it without decoding it.
  ByteWriter l;
  l.u8(uint8_t(d.layout_ref));
  if (d.layout_ref == LayoutRef::Explicit) encode_layout(l, d.layout);
  w.str(l.bytes());
}

// Reads the prefix; the layout section's bytes go to `layout` (empty: canonical).
DeltaSummary read_prefix(ByteReader& r, std::string_view* layout = nullptr) {
  DeltaSummary s;
  uint8_t flags = r.u8();
  if (flags & ~(kHasBase | kHasLayout | kCornerWindow | kPredictedPositions)) r.fail("bad delta flags");
  if ((flags & kPredictedPositions) && (flags & kHasBase)) r.fail("predicted positions in a delta with a base");
  if (flags & kHasBase) s.base = r.id();
  if (flags & kCornerWindow) s.corner_coding = CornerCoding::Window;
  s.predicted_positions = flags & kPredictedPositions;
  s.result = r.id();
  s.depth = r.varint();
  s.faces_added = r.varint();
  s.faces_deleted = r.varint();
  s.parent.vertices = r.varint();
  s.parent.texcoords = r.varint();
  s.parent.normals = r.varint();
  s.parent.faces = r.varint();
  if (!s.base && (s.parent.vertices || s.parent.faces || s.parent.texcoords || s.parent.normals))
    r.fail("a delta without base copies records");
  if (s.depth == 0) r.fail("delta depth 0");
  // Summaries are read from a prefix of the object (ObjectStore::delta_summary), which
  // may end inside the layout section: only readers that want it read it.
  if ((flags & kHasLayout) && layout) {
    std::string_view bytes = r.view(r.count(r.remaining()));
    if (bytes.empty()) r.fail("empty layout section");
    if (layout) *layout = bytes;
  }
  return s;
}

std::pair<LayoutRef, core::layout::FileLayout> decode_layout_section(std::string_view bytes) {
  if (bytes.empty()) return {LayoutRef::Canonical, {}};
  ByteReader r(bytes, "mesh delta layout");
  uint8_t ref = r.u8();
  if (ref != uint8_t(LayoutRef::SameAsBase) && ref != uint8_t(LayoutRef::Explicit)) r.fail("bad layout reference");
  std::pair<LayoutRef, core::layout::FileLayout> out{LayoutRef(ref), {}};
  if (out.first == LayoutRef::Explicit) out.second = decode_layout(r);
  r.expect_done();
  return out;
}

}  // namespace

size_t runs_total(const std::vector<Run>& runs) {
  size_t n = 0;
  for (const Run& r : runs) n += r.length;
  return n;
}

size_t runs_added(const std::vector<Run>& runs) {
  size_t n = 0;
  for (const Run& r : runs) n += r.added ? r.length : 0;
  return n;
}

MeshDelta compute_delta(const Mesh* parent, const Mesh& child, std::optional<ObjectId> base,
                        uint64_t base_depth) {
  static const Mesh kEmpty;
  const Mesh& p = parent ? *parent : kEmpty;
  MeshDelta d;
  d.base = base;
  d.result = ObjectId{};
  d.depth = base_depth + 1;
  d.parent = {p.vertex_count(), p.texcoord_count(), p.normal_count(), p.face_count(), 0, 0};  // as encoded
  d.child_fields = MeshRecordCodec::fields_of(child);
  d.added = header_of(child);

  bool vertices_comparable = same_schema(p.vertex_columns, child.vertex_columns);
  auto vmatch = match_table(vertices_comparable, p, child, p.vertex_count(), child.vertex_count(), vertex_key,
                            same_vertex_record);
  auto tmatch = match_table(p.texcoord_dim == child.texcoord_dim, p, child, p.texcoord_count(),
                            child.texcoord_count(), texcoord_key, same_texcoord_entry);
  auto nmatch = match_table(true, p, child, p.normal_count(), child.normal_count(), normal_key, same_normal_entry);
  d.vertex_runs = runs_of(vmatch);
  d.texcoord_runs = runs_of(tmatch);
  d.normal_runs = runs_of(nmatch);
  auto vmap = parent_to_child(d.vertex_runs, p.vertex_count());
  auto tmap = parent_to_child(d.texcoord_runs, p.texcoord_count());
  auto nmap = parent_to_child(d.normal_runs, p.normal_count());

  bool faces_comparable = same_schema(p.face_columns, child.face_columns);
  auto fmatch = match_table(faces_comparable, p, child, p.face_count(), child.face_count(), face_key,
                            same_face_as_stored);
  d.face_runs = runs_of(fmatch);
  size_t kept = 0;
  for (uint32_t c = 0; c < fmatch.size(); ++c) {
    if (fmatch[c] == kUnmatched) continue;
    ++kept;
    if (!copies_exactly(p, fmatch[c], child, c, vmap, tmap, nmap)) d.override_faces.push_back(c);
  }
  d.faces_added = child.face_count() - kept;
  d.faces_deleted = p.face_count() - kept;

  for (uint32_t v : added_indices(vmatch)) append_vertices(d.added, child, v, 1);
  for (uint32_t t : added_indices(tmatch))
    d.added.texcoords.insert(d.added.texcoords.end(), child.texcoords.begin() + size_t(t) * child.texcoord_dim,
                             child.texcoords.begin() + (size_t(t) + 1) * child.texcoord_dim);
  for (uint32_t n : added_indices(nmatch))
    d.added.normals.insert(d.added.normals.end(), child.normals.begin() + size_t(n) * 3,
                           child.normals.begin() + size_t(n) * 3 + 3);
  auto new_faces = added_indices(fmatch);
  new_faces.insert(new_faces.end(), d.override_faces.begin(), d.override_faces.end());
  for (uint32_t f : new_faces) append_faces(d.added, child, f, 1, {}, d.child_fields);
  return d;
}

Mesh apply_delta(const Mesh* parent, const MeshDelta& d) {
  const MeshDelta* one[] = {&d};
  return apply_chain(parent, one);
}

std::string encode_delta(const MeshDelta& d) {
  ByteWriter w;
  // A first version is a whole mesh: its positions may be predicted from its faces.
  const std::optional<std::string> predicted = d.base ? std::nullopt : encode_predicted_positions(d.added);
  write_prefix(w, d, predicted.has_value());
  // The header announces the child's table sizes; compute them from the runs.
  // The header announces the sizes of `added` (the new records); the child's follow.
  MeshRecordCodec::write_header(w, d.added);
  w.varint(runs_total(d.vertex_runs));
  w.varint(runs_total(d.texcoord_runs));
  w.varint(runs_total(d.normal_runs));
  w.varint(runs_total(d.face_runs));
  w.u8(d.child_fields);
  write_runs(w, d.vertex_runs);
  MeshRecordCodec::write_vertices(w, d.added, {}, !predicted);
  write_runs(w, d.texcoord_runs);
  MeshRecordCodec::write_texcoords(w, d.added, {});
  write_runs(w, d.normal_runs);
  MeshRecordCodec::write_normals(w, d.added, {});
  write_runs(w, d.face_runs);
  w.varint(d.override_faces.size());
  int64_t prev = -1;
  for (uint32_t f : d.override_faces) {
    w.varint(uint64_t(int64_t(f) - prev - 1));
    prev = f;
  }
  MeshRecordCodec::write_faces(w, d.added, {}, d.child_fields, CornerCoding::Window);
  if (predicted) w.raw(*predicted);
  return w.take();
}

MeshDelta decode_delta(std::string_view bytes) {
  ByteReader r(bytes, "mesh delta");
  MeshDelta d;
  std::string_view layout = {};
  DeltaSummary s = read_prefix(r, &layout);
  std::tie(d.layout_ref, d.layout) = decode_layout_section(layout);
  if (d.layout_ref == LayoutRef::SameAsBase && !s.base) r.fail("a first version cannot take its base's layout");
  d.base = s.base;
  d.result = s.result;
  d.depth = s.depth;
  d.faces_added = s.faces_added;
  d.faces_deleted = s.faces_deleted;
  d.parent = s.parent;
  TableCounts added = MeshRecordCodec::read_header(r, d.added);
  uint64_t child_v = r.varint(), child_t = r.varint(), child_n = r.varint(), child_f = r.varint();
  d.child_fields = r.u8();
  if (d.child_fields > 63) r.fail("bad face fields");
  added.flags = d.child_fields;
  d.vertex_runs = read_runs(r, child_v);
  if (runs_added(d.vertex_runs) != added.vertices) r.fail("new vertex count differs from its runs");
  MeshRecordCodec::read_vertices(r, d.added, added.vertices, !s.predicted_positions);
  d.texcoord_runs = read_runs(r, child_t);
  if (runs_added(d.texcoord_runs) != added.texcoords) r.fail("new texcoord count differs from its runs");
  MeshRecordCodec::read_texcoords(r, d.added, added.texcoords);
  d.normal_runs = read_runs(r, child_n);
  if (runs_added(d.normal_runs) != added.normals) r.fail("new normal count differs from its runs");
  MeshRecordCodec::read_normals(r, d.added, added.normals);
  d.face_runs = read_runs(r, child_f);
  d.override_faces.resize(r.count(std::min<uint64_t>(child_f, r.remaining())));
  int64_t prev = -1;
  for (auto& f : d.override_faces) {
    int64_t v = prev + 1 + int64_t(r.count(child_f));
    if (v >= int64_t(child_f)) r.fail("override face out of range");
    f = uint32_t(v);
    prev = v;
  }
  if (runs_added(d.face_runs) + d.override_faces.size() != added.faces)
    r.fail("new face count differs from its runs");
  MeshRecordCodec::read_faces(r, d.added, added.faces, added, s.corner_coding);
  if (s.predicted_positions) decode_predicted_positions(r, d.added);
  r.expect_done();
  if (d.added.corner_count() != added.corners) r.fail("corner count differs from the header");
  return d;
}

DeltaSummary read_delta_summary(std::string_view bytes) {
  ByteReader r(bytes, "mesh delta");
  return read_prefix(r);
}

std::pair<LayoutRef, core::layout::FileLayout> read_delta_layout(std::string_view bytes) {
  ByteReader r(bytes, "mesh delta");
  std::string_view layout;
  read_prefix(r, &layout);
  return decode_layout_section(layout);
}

std::vector<uint32_t> added_faces(const MeshDelta& d) {
  std::vector<uint32_t> out;
  uint32_t c = 0;
  for (const Run& r : d.face_runs) {
    if (r.added)
      for (uint32_t i = 0; i < r.length; ++i) out.push_back(c + i);
    c += r.length;
  }
  return out;
}

std::vector<uint32_t> deleted_faces(const MeshDelta& d) {
  std::vector<bool> kept(d.parent.faces, false);
  for (const Run& r : d.face_runs)
    if (!r.added)
      for (uint32_t i = 0; i < r.length && r.parent_start + i < kept.size(); ++i) kept[r.parent_start + i] = true;
  std::vector<uint32_t> out;
  for (uint32_t f = 0; f < kept.size(); ++f)
    if (!kept[f]) out.push_back(f);
  return out;
}

}  // namespace mvcs::objects
