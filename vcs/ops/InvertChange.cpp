#include "vcs/ops/InvertChange.h"

#include <unordered_map>

#include "core/geometry/MeshBuilder.h"
#include "objects/MeshRecords.h"
#include "objects/RecordKey.h"

namespace mvcs::vcs {
using core::kNone;
using core::Mesh;
using core::geometry::MeshBuilder;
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

// Restores faces of `parent` into a builder that started from `current`, on current's
// vertices where an identical one is kept (so restored faces reconnect), else on new ones.
class Restorer {
 public:
  Restorer(const Mesh& parent, const Mesh& current, const std::vector<bool>& kept_vertex, MeshBuilder& out)
      : parent_(parent), current_(current), out_(out), parent_keys_(objects::vertex_keys(parent)),
        parent_map_(parent.vertex_count(), kNone) {
    auto keys = objects::vertex_keys(current);
    for (size_t v = 0; v < current.vertex_count(); ++v)
      if (kept_vertex[v]) by_key_.emplace(keys[v], uint32_t(v));
  }

  // Restores face f; false (with `why`) when its data cannot be carried over.
  bool restore(uint32_t f, std::string& why) {
    if (!same_schema(parent_.face_columns, current_.face_columns)) {
      why = "its faces' attributes differ from the current version's";
      return false;
    }
    corners_.clear();
    for (uint32_t k = parent_.face_offsets[f]; k < parent_.face_offsets[f + 1]; ++k) {
      uint32_t v = parent_.corner_vertices[k];
      if (parent_map_[v] == kNone) {
        auto it = by_key_.find(parent_keys_[v]);
        if (it != by_key_.end()) {
          parent_map_[v] = it->second;
        } else {
          if (!same_schema(parent_.vertex_columns, current_.vertex_columns)) {
            why = "its vertices' attributes differ from the current version's";
            return false;
          }
          parent_map_[v] = out_.add_vertex(parent_, v);
          by_key_.emplace(parent_keys_[v], parent_map_[v]);
        }
      }
      corners_.push_back(parent_map_[v]);
    }
    if (!parent_.corner_texcoords.empty() && parent_.texcoord_dim != current_.texcoord_dim && current_.texcoord_count()) {
      why = "its texture coordinates have another dimension";
      return false;
    }
    out_.add_face(parent_, f, corners_);
    return true;
  }

 private:
  const Mesh& parent_;
  const Mesh& current_;
  MeshBuilder& out_;
  std::vector<RecordKey> parent_keys_;
  std::vector<uint32_t> parent_map_, corners_;
  std::unordered_map<RecordKey, uint32_t, KeyHash> by_key_;
};

// What reading the written file would give where a format stores less than a Mesh: STL
// files number their welded vertices by first use (core/StlFormat.h), and an OFF file has
// a face colour column only while some face has a colour (core/OffFormat.h).
Mesh as_the_format_reads(MeshBuilder& out, core::MeshFormat format) {
  Mesh m = out.finish(format == core::MeshFormat::Stl ? MeshBuilder::Compaction::FirstUse
                                                      : MeshBuilder::Compaction::Unused);
  if (format == core::MeshFormat::Off)
    std::erase_if(m.face_columns, [](const core::Column& c) { return c.name == "color" && c.is_list && c.values.empty(); });
  return m;
}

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
  // Vertices only the removed faces used go with them (MeshBuilder's Compaction::Unused);
  // restored faces reconnect to the others.
  std::vector<bool> kept_vertex(current.vertex_count(), false), used(current.vertex_count(), false);
  for (size_t f = 0; f < kcur.size(); ++f)
    for (uint32_t k = current.face_offsets[f]; k < current.face_offsets[f + 1]; ++k) {
      used[current.corner_vertices[k]] = true;
      if (!remove[f]) kept_vertex[current.corner_vertices[k]] = true;
    }
  for (const auto& pl : current.polylines)
    for (uint32_t v : pl.vertices) kept_vertex[v] = true;
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v]) kept_vertex[v] = true;  // unreferenced before: not the change's to drop

  MeshBuilder out(current);
  for (size_t f = 0; f < kcur.size(); ++f)
    if (remove[f]) out.remove_face(uint32_t(f));
  Restorer restorer(parent, current, kept_vertex, out);
  for (size_t f = 0; f < kp.size(); ++f) {
    if (parent_kept[f]) continue;
    auto it = in_current.find(kp[f]);
    if (it != in_current.end() && it->second > 0) {
      --it->second;  // already back
      continue;
    }
    std::string why;
    if (!restorer.restore(uint32_t(f), why)) {
      r.why = path + ": cannot restore the faces the commit deleted: " + why;
      return r;
    }
    ++r.faces_restored;
  }
  r.mesh = as_the_format_reads(out, current.format);
  return r;
}

}  // namespace mvcs::vcs
