#include "vcs/ops/InvertChange.h"

#include <unordered_map>

#include "core/MeshFile.h"
#include "core/ParseError.h"
#include "objects/MeshRecords.h"
#include "objects/RecordKey.h"

namespace mvcs::vcs {
using core::kNone;
using core::Mesh;
using objects::RecordKey;

namespace {

struct KeyHash {
  size_t operator()(const RecordKey& k) const { return size_t(k.low ^ (k.high * 0x9E3779B97F4A7C15ull)); }
};

// The schema of a column list: names, types, list-ness.
bool same_schema(const std::vector<core::Column>& a, const std::vector<core::Column>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].is_list != b[i].is_list) return false;
  return true;
}

void append_value(core::Column& dst, const core::Column& src, size_t i) {
  if (!src.is_list) {
    dst.values.push_back(src.values[i]);
    return;
  }
  if (dst.offsets.empty()) dst.offsets.push_back(0);
  for (uint32_t k = src.offsets[i]; k < src.offsets[i + 1]; ++k) dst.values.push_back(src.values[k]);
  dst.offsets.push_back(uint32_t(dst.values.size()));
}

// Builds the result face by face from `current` (kept faces) and `parent` (restored ones).
class Builder {
 public:
  explicit Builder(const Mesh& cur) : cur_(cur) {
    out_ = cur;
    out_.face_offsets = {0};
    out_.corner_vertices.clear();
    out_.corner_texcoords.clear();
    out_.corner_normals.clear();
    for (auto& c : out_.face_columns) {
      c.values.clear();
      c.offsets.clear();
      if (c.is_list) c.offsets.push_back(0);
    }
    out_.face_objects.clear();
    out_.face_groups.clear();
    out_.face_materials.clear();
    out_.face_smoothing.clear();
    for (size_t i = 0; i < out_.names.size(); ++i) name_index_[out_.names[i]] = uint32_t(i);
  }

  // Keeps current's vertices that `keep` marks, in order, and remaps polylines.
  void keep_vertices(const std::vector<bool>& keep) {
    cur_map_.assign(cur_.vertex_count(), kNone);
    Mesh& o = out_;
    o.positions.clear();
    for (auto& c : o.vertex_columns) {
      c.values.clear();
      c.offsets.clear();
      if (c.is_list) c.offsets.push_back(0);
    }
    auto vkeys = objects::vertex_keys(cur_);
    for (size_t v = 0; v < cur_.vertex_count(); ++v) {
      if (!keep[v]) continue;
      cur_map_[v] = uint32_t(o.vertex_count());
      for (int a = 0; a < 3; ++a) o.positions.push_back(cur_.positions[3 * v + a]);
      for (size_t c = 0; c < o.vertex_columns.size(); ++c) append_value(o.vertex_columns[c], cur_.vertex_columns[c], v);
      by_key_.emplace(vkeys[v], cur_map_[v]);
    }
    for (auto& pl : o.polylines)
      for (auto& v : pl.vertices) v = cur_map_[v];
  }

  void add_current_face(size_t f) { add_face(cur_, f, cur_map_, nullptr); }

  // Restores face f of `parent`; false (with `why`) when its data cannot be carried over.
  bool add_parent_face(const Mesh& parent, size_t f, std::string& why) {
    if (parent_map_.empty()) {
      parent_map_.assign(parent.vertex_count(), kNone);
      parent_keys_ = objects::vertex_keys(parent);
      tex_map_.assign(parent.texcoord_count(), kNone);
      nor_map_.assign(parent.normal_count(), kNone);
    }
    if (!same_schema(parent.face_columns, out_.face_columns)) {
      why = "its faces' attributes differ from the current version's";
      return false;
    }
    for (uint32_t k = parent.face_offsets[f]; k < parent.face_offsets[f + 1]; ++k) {
      uint32_t v = parent.corner_vertices[k];
      if (parent_map_[v] != kNone) continue;
      auto it = by_key_.find(parent_keys_[v]);
      if (it != by_key_.end()) {
        parent_map_[v] = it->second;
        continue;
      }
      if (!same_schema(parent.vertex_columns, out_.vertex_columns)) {
        why = "its vertices' attributes differ from the current version's";
        return false;
      }
      parent_map_[v] = uint32_t(out_.vertex_count());
      for (int a = 0; a < 3; ++a) out_.positions.push_back(parent.positions[3 * size_t(v) + a]);
      for (size_t c = 0; c < out_.vertex_columns.size(); ++c)
        append_value(out_.vertex_columns[c], parent.vertex_columns[c], v);
      by_key_.emplace(parent_keys_[v], parent_map_[v]);
    }
    if (!parent.corner_texcoords.empty() && parent.texcoord_dim != out_.texcoord_dim && out_.texcoord_count()) {
      why = "its texture coordinates have another dimension";
      return false;
    }
    return add_face(parent, f, parent_map_, &parent);
  }

  Mesh take() { return std::move(out_); }

 private:
  uint32_t intern(const Mesh& src, uint32_t name) {
    if (name == kNone) return kNone;
    auto [it, fresh] = name_index_.emplace(src.names[name], uint32_t(out_.names.size()));
    if (fresh) out_.names.push_back(src.names[name]);
    return it->second;
  }

  bool add_face(const Mesh& src, size_t f, const std::vector<uint32_t>& vmap, const Mesh* parent) {
    Mesh& o = out_;
    size_t corners_before = o.corner_count();
    for (uint32_t k = src.face_offsets[f]; k < src.face_offsets[f + 1]; ++k) {
      o.corner_vertices.push_back(vmap[src.corner_vertices[k]]);
      auto pool = [&](std::vector<uint32_t>& dst, const std::vector<uint32_t>& from, std::vector<double>& values,
                      const std::vector<double>& src_values, size_t dim, std::vector<uint32_t>* map) {
        uint32_t idx = from.empty() ? kNone : from[k];
        if (idx != kNone && map) {
          if ((*map)[idx] == kNone) {
            (*map)[idx] = uint32_t(values.size() / dim);
            for (size_t a = 0; a < dim; ++a) values.push_back(src_values[idx * dim + a]);
          }
          idx = (*map)[idx];
        }
        if (idx == kNone && dst.empty()) return;
        if (dst.size() < corners_before + (k - src.face_offsets[f])) dst.resize(corners_before + (k - src.face_offsets[f]), kNone);
        dst.push_back(idx);
      };
      if (o.texcoord_dim == 0) o.texcoord_dim = src.texcoord_dim;
      pool(o.corner_texcoords, src.corner_texcoords, o.texcoords, src.texcoords, src.texcoord_dim ? src.texcoord_dim : 1,
           parent ? &tex_map_ : nullptr);
      pool(o.corner_normals, src.corner_normals, o.normals, src.normals, 3, parent ? &nor_map_ : nullptr);
    }
    o.face_offsets.push_back(uint32_t(o.corner_count()));
    for (auto* v : {&o.corner_texcoords, &o.corner_normals})
      if (!v->empty() && v->size() < o.corner_count()) v->resize(o.corner_count(), kNone);
    for (size_t c = 0; c < o.face_columns.size(); ++c) append_value(o.face_columns[c], src.face_columns[c], f);
    // Grouping state: filled with kNone for earlier faces the first time a face sets it. A
    // kNone after a set state cannot be written; the face then takes the state before it.
    auto set_group = [&](std::vector<uint32_t>& dst, const std::vector<uint32_t>& s) {
      uint32_t v = s.empty() ? kNone : intern(src, s[f]);
      if (v == kNone && dst.empty()) return;
      if (dst.size() < o.face_count() - 1) dst.resize(o.face_count() - 1, kNone);
      if (v == kNone) v = dst.empty() ? kNone : dst.back();
      dst.push_back(v);
    };
    set_group(o.face_objects, src.face_objects);
    set_group(o.face_groups, src.face_groups);
    set_group(o.face_materials, src.face_materials);
    set_group(o.face_smoothing, src.face_smoothing);
    return true;
  }

  const Mesh& cur_;
  Mesh out_;
  std::vector<uint32_t> cur_map_, parent_map_, tex_map_, nor_map_;
  std::vector<RecordKey> parent_keys_;
  std::unordered_map<RecordKey, uint32_t, KeyHash> by_key_;
  std::unordered_map<std::string, uint32_t> name_index_;
};

}  // namespace

InvertResult invert_change(const Mesh& parent, const Mesh& child, const Mesh& current, const std::string& path) {
  InvertResult r;
  auto kp = objects::face_keys(parent), kc = objects::face_keys(child), kcur = objects::face_keys(current);
  // What the change added and deleted, as multisets of keys.
  std::vector<uint32_t> child_match = objects::match_records(kp, kc);
  std::vector<bool> parent_kept(kp.size(), false);
  std::unordered_map<RecordKey, int64_t, KeyHash> to_remove;
  for (size_t f = 0; f < kc.size(); ++f) {
    if (child_match[f] == UINT32_MAX) ++to_remove[kc[f]];
    else parent_kept[child_match[f]] = true;
  }
  // Remove from current what the change added; all of it must still be there.
  std::vector<bool> remove(kcur.size(), false);
  std::unordered_map<RecordKey, int64_t, KeyHash> in_current;
  for (size_t f = 0; f < kcur.size(); ++f) {
    ++in_current[kcur[f]];
    auto it = to_remove.find(kcur[f]);
    if (it != to_remove.end() && it->second > 0) {
      --it->second;
      remove[f] = true;
      ++r.faces_removed;
      --in_current[kcur[f]];
    }
  }
  size_t missing = 0;
  for (const auto& [k, n] : to_remove) missing += size_t(n);
  if (missing) {
    r.why = path + ": " + std::to_string(missing) + " of the faces the commit added are gone or changed since";
    return r;
  }
  std::vector<bool> keep_vertex(current.vertex_count(), false), used(current.vertex_count(), false);
  for (size_t f = 0; f < kcur.size(); ++f)
    for (uint32_t k = current.face_offsets[f]; k < current.face_offsets[f + 1]; ++k) {
      used[current.corner_vertices[k]] = true;
      if (!remove[f]) keep_vertex[current.corner_vertices[k]] = true;
    }
  for (const auto& pl : current.polylines)
    for (uint32_t v : pl.vertices) keep_vertex[v] = true;
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v]) keep_vertex[v] = true;  // unreferenced before: not the change's to drop

  Builder b(current);
  b.keep_vertices(keep_vertex);
  for (size_t f = 0; f < kcur.size(); ++f)
    if (!remove[f]) b.add_current_face(f);
  for (size_t f = 0; f < kp.size(); ++f) {
    if (parent_kept[f]) continue;
    auto it = in_current.find(kp[f]);
    if (it != in_current.end() && it->second > 0) {
      --it->second;  // already back
      continue;
    }
    std::string why;
    if (!b.add_parent_face(parent, f, why)) {
      r.why = path + ": cannot restore the faces the commit deleted: " + why;
      return r;
    }
    ++r.faces_restored;
  }
  // Written and read back: exactly what a checkout writes and a parse of it gives.
  Mesh built = b.take();
  try {
    r.mesh = core::read_mesh(core::write_mesh(built), current.format, path);
  } catch (const core::ParseError& e) {
    r.why = path + ": the reverted mesh does not write back cleanly (" + e.what() + ")";
    r.mesh.reset();
  }
  return r;
}

}  // namespace mvcs::vcs
