#include "objects/MeshDelta.h"

#include <algorithm>
#include <tuple>
#include <unordered_map>

#include "core/MeshCheck.h"
#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/CorruptObject.h"
#include "objects/LayoutCodec.h"
#include "objects/MeshRecords.h"

namespace mvcs::objects {
using core::Column;
using core::kNone;
using core::Mesh;

namespace {

constexpr uint32_t kUnmatched = UINT32_MAX;

// Everything of `m` but its tables, with empty tables of the same schema.
Mesh header_of(const Mesh& m) {
  Mesh h;
  h.take_file_fields(m);
  h.texcoord_dim = m.texcoord_dim;
  for (const auto* src : {&m.vertex_columns, &m.face_columns}) {
    auto& dst = src == &m.vertex_columns ? h.vertex_columns : h.face_columns;
    for (const Column& c : *src) {
      Column e;
      e.name = c.name;
      e.type = c.type;
      e.is_list = c.is_list;
      e.count_type = c.count_type;
      if (e.is_list) e.offsets = {0};
      dst.push_back(std::move(e));
    }
  }
  h.names = m.names;
  h.polylines = m.polylines;
  h.material_libraries = m.material_libraries;
  return h;
}

bool same_schema(const std::vector<Column>& a, const std::vector<Column>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].is_list != b[i].is_list ||
        a[i].count_type != b[i].count_type)
      return false;
  return true;
}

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

// parent index -> child index for records the runs copy (first copy wins).
std::vector<uint32_t> parent_to_child(const std::vector<Run>& runs, size_t parent_count) {
  std::vector<uint32_t> map(parent_count, kNone);
  uint32_t c = 0;
  for (const Run& r : runs) {
    if (!r.added)
      for (uint32_t i = 0; i < r.length; ++i)
        if (map[r.parent_start + i] == kNone) map[r.parent_start + i] = c + i;
    c += r.length;
  }
  return map;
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

// Appends records [first, first+count) of a column.
void copy_values(Column& dst, const Column& src, size_t first, size_t count) {
  if (!src.is_list) {
    dst.values.insert(dst.values.end(), src.values.begin() + first, src.values.begin() + first + count);
    return;
  }
  uint32_t base = uint32_t(dst.values.size()) - src.offsets[first];
  dst.values.insert(dst.values.end(), src.values.begin() + src.offsets[first],
                    src.values.begin() + src.offsets[first + count]);
  for (size_t i = first + 1; i <= first + count; ++i) dst.offsets.push_back(src.offsets[i] + base);
}

struct FaceMaps {
  const std::vector<uint32_t>* vertices = nullptr;  // nullptr: identity
  const std::vector<uint32_t>* texcoords = nullptr;
  const std::vector<uint32_t>* normals = nullptr;
  const std::vector<uint32_t>* names = nullptr;
};

uint32_t through(const std::vector<uint32_t>* map, uint32_t i) {
  if (!map || i == kNone) return i;
  return i < map->size() ? (*map)[i] : kNone;
}

// Appends faces [first, first+count) of `src` to `dst`, translating indices by `maps`;
// `fields` are dst's. Array by array, so long copy runs cost little more than memcpy.
void append_faces(Mesh& dst, const Mesh& src, uint32_t first, uint32_t count, const FaceMaps& maps, uint8_t fields) {
  if (count == 0) return;
  uint32_t c0 = src.face_offsets[first], c1 = src.face_offsets[first + count];
  uint32_t shift = uint32_t(dst.corner_vertices.size()) - c0;
  for (uint32_t f = first + 1; f <= first + count; ++f) dst.face_offsets.push_back(src.face_offsets[f] + shift);
  size_t at = dst.corner_vertices.size();
  dst.corner_vertices.resize(at + (c1 - c0));
  for (uint32_t c = c0; c < c1; ++c) {
    uint32_t v = through(maps.vertices, src.corner_vertices[c]);
    if (v == kNone) throw CorruptObject("mesh delta: copies a face whose vertex was not kept");
    dst.corner_vertices[at + (c - c0)] = v;
  }
  auto corners = [&](uint8_t bit, std::vector<uint32_t>& d, const std::vector<uint32_t>& s,
                     const std::vector<uint32_t>* map) {
    if (!(fields & bit)) return;
    if (s.empty()) {
      d.insert(d.end(), c1 - c0, kNone);
      return;
    }
    for (uint32_t c = c0; c < c1; ++c) d.push_back(through(map, s[c]));
  };
  corners(MeshRecordCodec::kCornerTexcoords, dst.corner_texcoords, src.corner_texcoords, maps.texcoords);
  corners(MeshRecordCodec::kCornerNormals, dst.corner_normals, src.corner_normals, maps.normals);
  for (size_t k = 0; k < dst.face_columns.size(); ++k) copy_values(dst.face_columns[k], src.face_columns[k], first, count);
  auto state = [&](uint8_t bit, std::vector<uint32_t>& d, const std::vector<uint32_t>& s, bool names) {
    if (!(fields & bit)) return;
    if (s.empty()) {
      d.insert(d.end(), count, names ? kNone : 0);
      return;
    }
    for (uint32_t f = first; f < first + count; ++f) d.push_back(names ? through(maps.names, s[f]) : s[f]);
  };
  state(MeshRecordCodec::kObjects, dst.face_objects, src.face_objects, true);
  state(MeshRecordCodec::kGroups, dst.face_groups, src.face_groups, true);
  state(MeshRecordCodec::kMaterials, dst.face_materials, src.face_materials, true);
  state(MeshRecordCodec::kSmoothing, dst.face_smoothing, src.face_smoothing, false);
}

void append_vertices(Mesh& dst, const Mesh& src, size_t first, size_t count) {
  dst.positions.insert(dst.positions.end(), src.positions.begin() + 3 * first,
                       src.positions.begin() + 3 * (first + count));
  for (size_t k = 0; k < dst.vertex_columns.size(); ++k)
    copy_values(dst.vertex_columns[k], src.vertex_columns[k], first, count);
}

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

// Applies `runs` to a fixed-width table of doubles.
void apply_pool(std::vector<double>& out, const std::vector<double>* parent, size_t parent_count,
                const std::vector<double>& added, const std::vector<Run>& runs, size_t dim,
                const char* what) {
  size_t next = 0;
  for (const Run& r : runs) {
    if (r.added) {
      if ((next + r.length) * dim > added.size()) throw CorruptObject(std::string("mesh delta: too few new ") + what);
      out.insert(out.end(), added.begin() + next * dim, added.begin() + (next + r.length) * dim);
      next += r.length;
    } else {
      if (!parent || uint64_t(r.parent_start) + r.length > parent_count)
        throw CorruptObject(std::string("mesh delta: copies ") + what + " the base does not have");
      out.insert(out.end(), parent->begin() + size_t(r.parent_start) * dim,
                 parent->begin() + (size_t(r.parent_start) + r.length) * dim);
    }
  }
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

constexpr uint8_t kHasBase = 1, kHasLayout = 2;

void write_prefix(ByteWriter& w, const MeshDelta& d) {
  w.u8((d.base ? kHasBase : 0) | (d.layout_ref != LayoutRef::Canonical ? kHasLayout : 0));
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
  if (flags & ~(kHasBase | kHasLayout)) r.fail("bad delta flags");
  if (flags & kHasBase) s.base = r.id();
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
  static const Mesh kEmpty;
  const Mesh& p = parent ? *parent : kEmpty;
  if (p.vertex_count() != d.parent.vertices || p.texcoord_count() != d.parent.texcoords ||
      p.normal_count() != d.parent.normals || p.face_count() != d.parent.faces)
    throw CorruptObject("mesh delta: the base mesh has other table sizes than the delta expects");
  Mesh child = header_of(d.added);
  const Mesh& a = d.added;

  // Vertices: positions and columns travel together.
  {
    size_t next = 0;
    bool same = same_schema(p.vertex_columns, child.vertex_columns);
    for (const Run& r : d.vertex_runs) {
      if (r.added) {
        if (next + r.length > a.vertex_count()) throw CorruptObject("mesh delta: too few new vertices");
        append_vertices(child, a, next, r.length);
        next += r.length;
      } else {
        if (!same) throw CorruptObject("mesh delta: copies vertices across a schema change");
        if (uint64_t(r.parent_start) + r.length > p.vertex_count())
          throw CorruptObject("mesh delta: copies vertices the base does not have");
        append_vertices(child, p, r.parent_start, r.length);
      }
    }
  }
  if (p.texcoord_dim != child.texcoord_dim && runs_added(d.texcoord_runs) != runs_total(d.texcoord_runs))
    throw CorruptObject("mesh delta: copies texcoords across a dimension change");
  apply_pool(child.texcoords, &p.texcoords, p.texcoord_count(), a.texcoords, d.texcoord_runs,
             child.texcoord_dim, "texcoords");
  apply_pool(child.normals, &p.normals, p.normal_count(), a.normals, d.normal_runs, 3, "normals");

  auto vmap = parent_to_child(d.vertex_runs, p.vertex_count());
  auto tmap = parent_to_child(d.texcoord_runs, p.texcoord_count());
  auto nmap = parent_to_child(d.normal_runs, p.normal_count());
  std::unordered_map<std::string_view, uint32_t> child_names;
  for (uint32_t i = 0; i < child.names.size(); ++i) child_names.emplace(child.names[i], i);
  std::vector<uint32_t> name_map(p.names.size(), kNone);
  for (uint32_t i = 0; i < p.names.size(); ++i)
    if (auto it = child_names.find(p.names[i]); it != child_names.end()) name_map[i] = it->second;
  FaceMaps maps{&vmap, &tmap, &nmap, &name_map};

  bool faces_same = same_schema(p.face_columns, child.face_columns);
  size_t new_count = runs_added(d.face_runs);
  if (new_count + d.override_faces.size() != a.face_count())
    throw CorruptObject("mesh delta: face records do not match its runs");
  child.face_offsets.reserve(d.parent.faces + a.face_count() + 1);
  child.corner_vertices.reserve(p.corner_count() + a.corner_count());
  size_t next_new = 0, next_override = 0;
  uint32_t c = 0;  // child index of the run's first face
  for (const Run& r : d.face_runs) {
    if (r.added) {
      append_faces(child, a, uint32_t(next_new), r.length, {}, d.child_fields);
      next_new += r.length;
      c += r.length;
      continue;
    }
    if (!faces_same) throw CorruptObject("mesh delta: copies faces across a schema change");
    if (uint64_t(r.parent_start) + r.length > p.face_count())
      throw CorruptObject("mesh delta: copies faces the base does not have");
    // Copy the run in stretches between its override faces.
    uint32_t done = 0;
    while (done < r.length) {
      uint32_t stop = r.length;
      if (next_override < d.override_faces.size() && d.override_faces[next_override] < c + r.length)
        stop = d.override_faces[next_override] - c;
      if (stop < done) throw CorruptObject("mesh delta: override faces out of order");
      append_faces(child, p, r.parent_start + done, stop - done, maps, d.child_fields);
      done = stop;
      if (done < r.length) {
        append_faces(child, a, uint32_t(new_count + next_override++), 1, {}, d.child_fields);
        ++done;
      }
    }
    c += r.length;
  }
  if (next_override != d.override_faces.size()) throw CorruptObject("mesh delta: stray override");
  if (std::string problem = core::mesh_problem(child); !problem.empty())
    throw CorruptObject("mesh delta: rebuilt mesh is invalid: " + problem);
  return child;
}

std::string encode_delta(const MeshDelta& d) {
  ByteWriter w;
  write_prefix(w, d);
  // The header announces the child's table sizes; compute them from the runs.
  // The header announces the sizes of `added` (the new records); the child's follow.
  MeshRecordCodec::write_header(w, d.added);
  w.varint(runs_total(d.vertex_runs));
  w.varint(runs_total(d.texcoord_runs));
  w.varint(runs_total(d.normal_runs));
  w.varint(runs_total(d.face_runs));
  w.u8(d.child_fields);
  write_runs(w, d.vertex_runs);
  MeshRecordCodec::write_vertices(w, d.added, {});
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
  MeshRecordCodec::write_faces(w, d.added, {}, d.child_fields);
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
  MeshRecordCodec::read_vertices(r, d.added, added.vertices);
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
  MeshRecordCodec::read_faces(r, d.added, added.faces, added);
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
