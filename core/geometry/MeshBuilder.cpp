#include "core/geometry/MeshBuilder.h"

#include <algorithm>
#include <string>

namespace mvcs::core::geometry {
namespace {

const Column* matching_column(const Column& like, const std::vector<Column>& columns) {
  for (const Column& c : columns)
    if (c.name == like.name && c.is_list == like.is_list) return &c;
  return nullptr;
}

Column empty_like(const Column& c) {
  Column out;
  out.name = c.name;
  out.type = c.type;
  out.is_list = c.is_list;
  out.count_type = c.count_type;
  if (c.is_list) out.offsets.push_back(0);
  return out;
}

// Appends the value of element `i` of `src` (nullptr: a zero, or an empty list) to `dst`.
void append_value(Column& dst, const Column* src, size_t i) {
  if (dst.is_list) {
    if (src) dst.values.insert(dst.values.end(), src->values.begin() + src->offsets[i], src->values.begin() + src->offsets[i + 1]);
    dst.offsets.push_back(uint32_t(dst.values.size()));
  } else {
    dst.values.push_back(src ? src->values[i] : 0.0);
  }
}

uint32_t state_of(const std::vector<uint32_t>& v, uint32_t f) { return v.empty() ? kNone : v[f]; }

// Names by value, in order of first use.
class NameTable {
 public:
  uint32_t intern(const std::string* name) {
    if (!name) return kNone;
    auto [it, fresh] = ids_.try_emplace(*name, uint32_t(names_.size()));
    if (fresh) names_.push_back(*name);
    return it->second;
  }
  const std::string& name(uint32_t id) const { return names_[id]; }
  size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, uint32_t> ids_;
};

const std::string* name_in(const Mesh& m, uint32_t id) { return id == kNone ? nullptr : &m.names[id]; }

}  // namespace

MeshBuilder::MeshBuilder(const Mesh& start) : start_(start) {
  sources_.push_back({&start, {}, {}, {}, {}});  // the start's columns and pools are the result's own
  source_index_.emplace(&start, kStart);
  moved_index_.assign(start.vertex_count(), kNone);
  removed_vertex_.assign(start.vertex_count(), 0);
  start_face_.assign(start.face_count(), kNone);
  libraries_ = start.material_libraries;
}

uint32_t MeshBuilder::source_of(const Mesh& m) {
  auto [it, fresh] = source_index_.try_emplace(&m, uint32_t(sources_.size()));
  if (fresh) {
    Source s{&m, {}, {}, {}, {}};
    for (const Column& c : start_.vertex_columns) s.vertex_columns.push_back(matching_column(c, m.vertex_columns));
    for (const Column& c : start_.face_columns) s.face_columns.push_back(matching_column(c, m.face_columns));
    s.texcoord_ids.assign(m.texcoord_count(), kNone);
    s.normal_ids.assign(m.normal_count(), kNone);
    sources_.push_back(std::move(s));
  }
  return it->second;
}

uint32_t MeshBuilder::add_vertex(const Mesh& src, uint32_t w) {
  added_.push_back({source_of(src), w, position(src, w)});
  return uint32_t(vertex_count() - 1);
}

uint32_t MeshBuilder::add_vertex(const Vec3& p) {
  added_.push_back({kBare, 0, p});
  return uint32_t(vertex_count() - 1);
}

void MeshBuilder::set_vertex(uint32_t v, const Mesh& src, uint32_t w) {
  moved_index_[v] = uint32_t(moved_.size());
  moved_.push_back({source_of(src), w, position(src, w)});
}

void MeshBuilder::remove_vertex(uint32_t v) { removed_vertex_[v] = 1; }

void MeshBuilder::remove_face(uint32_t f) { start_face_[f] = kRemoved; }

MeshBuilder::FaceFrom MeshBuilder::face_from(uint32_t source, uint32_t g, std::span<const uint32_t> corners) {
  FaceFrom f{source, g, uint32_t(corners_.size()), uint32_t(corners.size())};
  corners_.insert(corners_.end(), corners.begin(), corners.end());
  return f;
}

void MeshBuilder::replace_face(uint32_t f, const Mesh& src, uint32_t g, std::span<const uint32_t> corners,
                               KeptValues keep) {
  start_face_[f] = uint32_t(faces_.size());
  FaceFrom face = face_from(source_of(src), g, corners);
  face.start_face = f;
  face.keep = keep;
  faces_.push_back(face);
}

uint32_t MeshBuilder::start_corner(uint32_t start_face, uint32_t v) const {
  for (uint32_t k = start_.face_offsets[start_face]; k < start_.face_offsets[start_face + 1]; ++k)
    if (start_.corner_vertices[k] == v) return k;
  return kNone;
}

void MeshBuilder::add_face(const Mesh& src, uint32_t g, std::span<const uint32_t> corners) {
  appended_.push_back(uint32_t(faces_.size()));
  faces_.push_back(face_from(source_of(src), g, corners));
}

void MeshBuilder::add_face(std::span<const uint32_t> corners) {
  appended_.push_back(uint32_t(faces_.size()));
  faces_.push_back(face_from(kBare, 0, corners));
}

void MeshBuilder::add_material_libraries(const Mesh& src) {
  for (const std::string& lib : src.material_libraries)
    if (std::find(libraries_.begin(), libraries_.end(), lib) == libraries_.end()) libraries_.push_back(lib);
}

std::vector<MeshBuilder::FaceFrom> MeshBuilder::result_faces() const {
  std::vector<FaceFrom> faces;
  faces.reserve(start_face_.size() + appended_.size());
  for (uint32_t f = 0; f < start_face_.size(); ++f) {
    if (start_face_[f] == kNone)
      faces.push_back({kStart, f, start_.face_offsets[f], start_.face_size(f), true});
    else if (start_face_[f] != kRemoved)
      faces.push_back(faces_[start_face_[f]]);
  }
  for (uint32_t i : appended_) faces.push_back(faces_[i]);
  return faces;
}

const uint32_t* MeshBuilder::corners_of(const FaceFrom& f) const {
  return (f.kept_start ? start_.corner_vertices.data() : corners_.data()) + f.first;
}

void MeshBuilder::number_vertices(Compaction compaction, const std::vector<FaceFrom>& faces) {
  const size_t n = vertex_count(), n_start = start_.vertex_count();
  result_id_.assign(n, kNone);
  uint32_t next = 0;
  if (compaction == Compaction::None) {
    for (uint32_t& id : result_id_) id = next++;
    return;
  }
  if (compaction == Compaction::FirstUse) {
    auto use = [&](uint32_t v) {
      if (result_id_[v] == kNone) result_id_[v] = next++;
    };
    for (const FaceFrom& f : faces) std::for_each(corners_of(f), corners_of(f) + f.count, use);
    for (const Polyline& p : start_.polylines) std::for_each(p.vertices.begin(), p.vertices.end(), use);
    return;
  }
  std::vector<uint8_t> used(n, 0), used_in_start(n_start, 0);
  for (const FaceFrom& f : faces)
    for (const uint32_t* c = corners_of(f); c != corners_of(f) + f.count; ++c) used[*c] = 1;
  for (const Polyline& p : start_.polylines)
    for (uint32_t v : p.vertices) used[v] = 1;
  for (uint32_t v : start_.corner_vertices) used_in_start[v] = 1;
  for (uint32_t v = 0; v < n; ++v)
    if (used[v] || (v < n_start && !used_in_start[v] && !removed_vertex_[v])) result_id_[v] = next++;
}

void MeshBuilder::write_vertices(Mesh& out) const {
  const uint32_t n_start = uint32_t(start_.vertex_count());
  std::vector<uint32_t> order;  // builder ids in result order
  for (uint32_t v = 0; v < result_id_.size(); ++v)
    if (result_id_[v] != kNone) {
      if (order.size() <= result_id_[v]) order.resize(result_id_[v] + 1);
      order[result_id_[v]] = v;
    }
  auto from = [&](uint32_t v) -> const VertexFrom* {
    if (v >= n_start) return &added_[v - n_start];
    return moved_index_[v] == kNone ? nullptr : &moved_[moved_index_[v]];
  };
  out.positions.reserve(3 * order.size());
  for (uint32_t v : order) {
    const VertexFrom* f = from(v);
    const Vec3 p = f ? f->position : position(start_, v);
    out.positions.insert(out.positions.end(), p.begin(), p.end());
  }
  for (size_t k = 0; k < start_.vertex_columns.size(); ++k) {
    const Column& own = start_.vertex_columns[k];
    Column col = empty_like(own);
    for (uint32_t v : order) {
      const VertexFrom* f = from(v);
      const Column* src = f == nullptr             ? &own
                          : f->source == kBare     ? nullptr
                          : f->source == kStart    ? &own
                                                   : sources_[f->source].vertex_columns[k];
      if (f && !src && v < n_start) {
        append_value(col, &own, v);  // a moved vertex keeps the values its source lacks
        continue;
      }
      append_value(col, src, f ? f->vertex : v);
    }
    out.vertex_columns.push_back(std::move(col));
  }
}

uint32_t MeshBuilder::pooled(Source& s, bool texcoord, uint32_t index, Mesh& out) {
  std::vector<uint32_t>& ids = texcoord ? s.texcoord_ids : s.normal_ids;
  if (ids[index] != kNone) return ids[index];
  const Mesh& m = *s.mesh;
  if (texcoord && out.texcoords.empty()) out.texcoord_dim = m.texcoord_dim;
  const size_t dim = texcoord ? m.texcoord_dim : 3, out_dim = texcoord ? out.texcoord_dim : 3;
  const std::vector<double>& pool = texcoord ? m.texcoords : m.normals;
  double values[3] = {0, 0, 0};
  for (size_t k = 0; k < out_dim && k < dim; ++k) values[k] = pool[index * dim + k];
  return ids[index] = pool_entry(texcoord, values, out);
}

// Reusing an equal entry keeps a merge from duplicating the pools (Blender writes each
// distinct normal once, and a merge of two of its files should too).
uint32_t MeshBuilder::pool_entry(bool texcoord, const double* values, Mesh& out) {
  const size_t dim = texcoord ? out.texcoord_dim : 3;
  std::vector<double>& pool = texcoord ? out.texcoords : out.normals;
  auto& index = pool_index_[texcoord ? 0 : 1];
  auto key = [dim](const double* v) { return std::string(reinterpret_cast<const char*>(v), dim * sizeof(double)); };
  if (index.empty() && dim)
    for (size_t i = 0; i * dim < pool.size(); ++i) index.try_emplace(key(pool.data() + i * dim), uint32_t(i));
  const uint32_t next = uint32_t(dim ? pool.size() / dim : 0);
  auto [it, fresh] = index.try_emplace(key(values), next);
  if (fresh) pool.insert(pool.end(), values, values + dim);
  return it->second;
}

void MeshBuilder::write_corners(Mesh& out, const std::vector<FaceFrom>& faces) {
  out.face_offsets.reserve(faces.size() + 1);
  for (const FaceFrom& f : faces) {
    for (const uint32_t* c = corners_of(f); c != corners_of(f) + f.count; ++c) out.corner_vertices.push_back(result_id_[*c]);
    out.face_offsets.push_back(uint32_t(out.corner_vertices.size()));
  }
  bool any_t = !start_.corner_texcoords.empty(), any_n = !start_.corner_normals.empty();
  for (const FaceFrom& f : faces)
    if (f.source != kBare) {
      any_t = any_t || !sources_[f.source].mesh->corner_texcoords.empty();
      any_n = any_n || !sources_[f.source].mesh->corner_normals.empty();
    }
  auto corner_attributes = [&](bool texcoord, std::vector<uint32_t>& dst) {
    dst.reserve(out.corner_vertices.size());
    for (const FaceFrom& f : faces) {
      if (f.source == kBare) {
        dst.insert(dst.end(), f.count, kNone);
        continue;
      }
      Source& s = sources_[f.source];
      const std::vector<uint32_t>& src = texcoord ? s.mesh->corner_texcoords : s.mesh->corner_normals;
      const std::vector<uint32_t>& own = texcoord ? start_.corner_texcoords : start_.corner_normals;
      const bool keep = f.start_face != kNone && (texcoord ? f.keep.texcoords : f.keep.normals);
      const uint32_t first = s.mesh->face_offsets[f.face];
      for (uint32_t k = first; k < first + f.count; ++k) {
        const uint32_t c = keep ? start_corner(f.start_face, corners_of(f)[k - first]) : kNone;
        if (c != kNone) {
          dst.push_back(own.empty() ? kNone : own[c]);
          continue;
        }
        uint32_t i = src.empty() ? kNone : src[k];
        dst.push_back(i == kNone || f.source == kStart ? i : pooled(s, texcoord, i, out));
      }
    }
    if (std::all_of(dst.begin(), dst.end(), [](uint32_t i) { return i == kNone; })) dst.clear();
  };
  if (any_t) corner_attributes(true, out.corner_texcoords);
  if (any_n) corner_attributes(false, out.corner_normals);
}

void MeshBuilder::write_face_columns(Mesh& out, const std::vector<FaceFrom>& faces) const {
  for (size_t k = 0; k < start_.face_columns.size(); ++k) {
    const Column& own = start_.face_columns[k];
    Column col = empty_like(own);
    for (const FaceFrom& f : faces) {
      if (f.start_face != kNone && f.keep.columns) {
        append_value(col, &own, f.start_face);
        continue;
      }
      const Column* src = f.source == kBare ? nullptr : f.source == kStart ? &own : sources_[f.source].face_columns[k];
      append_value(col, src, f.face);
    }
    out.face_columns.push_back(std::move(col));
  }
}

void MeshBuilder::write_states(Mesh& out, const std::vector<FaceFrom>& faces) const {
  auto has_state = [&](std::vector<uint32_t> Mesh::*member) {
    if (!(start_.*member).empty()) return true;
    for (const FaceFrom& f : faces)
      if (f.source != kBare && !(sources_[f.source].mesh->*member).empty()) return true;
    return false;
  };
  // A face without a state takes the one before it, as a reader would.
  auto fill = [&](std::vector<uint32_t>& dst, auto&& value_of) {
    uint32_t last = kNone;
    for (const FaceFrom& f : faces) {
      uint32_t v = f.start_face != kNone && f.keep.states ? value_of(start_, f.start_face)
                   : f.source == kBare                    ? kNone
                                                          : value_of(*sources_[f.source].mesh, f.face);
      dst.push_back(last = v == kNone ? last : v);
    }
  };
  NameTable raw;
  std::vector<uint32_t> Mesh::*const name_members[3] = {&Mesh::face_objects, &Mesh::face_groups, &Mesh::face_materials};
  for (auto member : name_members)
    if (has_state(member))
      fill(out.*member, [&](const Mesh& m, uint32_t f) { return raw.intern(name_in(m, state_of(m.*member, f))); });
  if (has_state(&Mesh::face_smoothing))
    fill(out.face_smoothing, [](const Mesh& m, uint32_t f) { return state_of(m.face_smoothing, f); });
  for (const Polyline& p : start_.polylines) {
    Polyline q = p;
    for (uint32_t& v : q.vertices) v = result_id_[v];
    q.object = raw.intern(name_in(start_, p.object));
    q.group = raw.intern(name_in(start_, p.group));
    q.material = raw.intern(name_in(start_, p.material));
    out.polylines.push_back(std::move(q));
  }
  // Names in order of first use: faces (object, group, material), then polylines.
  std::vector<uint32_t> id(raw.size(), kNone);
  auto use = [&](uint32_t& r) {
    if (r == kNone) return;
    if (id[r] == kNone) {
      id[r] = uint32_t(out.names.size());
      out.names.push_back(raw.name(r));
    }
    r = id[r];
  };
  for (size_t f = 0; f < faces.size(); ++f)
    for (auto member : name_members)
      if (!(out.*member).empty()) use((out.*member)[f]);
  for (Polyline& p : out.polylines) {
    use(p.object);
    use(p.group);
    use(p.material);
  }
}

Mesh MeshBuilder::finish(Compaction compaction) {
  Mesh out;
  out.take_file_fields(start_);
  out.material_libraries = libraries_;
  out.texcoord_dim = start_.texcoord_dim;
  out.texcoords = start_.texcoords;
  out.normals = start_.normals;
  const std::vector<FaceFrom> faces = result_faces();
  result_face_.assign(start_face_.size(), kNone);
  for (uint32_t f = 0, next = 0; f < start_face_.size(); ++f)
    if (start_face_[f] != kRemoved) result_face_[f] = next++;
  number_vertices(compaction, faces);
  write_vertices(out);
  write_corners(out, faces);
  write_face_columns(out, faces);
  write_states(out, faces);
  return out;
}

}  // namespace mvcs::core::geometry
