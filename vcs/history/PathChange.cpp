#include "vcs/history/PathChange.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <set>

#include "objects/MeshDelta.h"
#include "vcs/history/RenameDetection.h"

namespace mvcs::vcs {

using objects::EntryKind;

namespace {

// Every table in the same order; file-level fields (comments, headers) may differ.
bool same_tables(const core::Mesh& a, const core::Mesh& b) {
  return a.positions == b.positions && a.positions_are_float32 == b.positions_are_float32 &&
         a.vertex_columns == b.vertex_columns && a.texcoord_dim == b.texcoord_dim && a.texcoords == b.texcoords &&
         a.normals == b.normals && a.face_offsets == b.face_offsets && a.corner_vertices == b.corner_vertices &&
         a.corner_texcoords == b.corner_texcoords && a.corner_normals == b.corner_normals &&
         a.face_columns == b.face_columns && a.names == b.names && a.face_objects == b.face_objects &&
         a.face_groups == b.face_groups && a.face_materials == b.face_materials &&
         a.face_smoothing == b.face_smoothing && a.polylines == b.polylines &&
         a.material_libraries == b.material_libraries;
}

// By bits, as exact identity compares them (and so that NaN coordinates sort).
std::vector<std::array<uint64_t, 3>> sorted_positions(const core::Mesh& m) {
  std::vector<std::array<uint64_t, 3>> p(m.vertex_count());
  for (size_t v = 0; v < p.size(); ++v)
    for (size_t k = 0; k < 3; ++k) p[v][k] = std::bit_cast<uint64_t>(m.positions[3 * v + k]);
  std::sort(p.begin(), p.end());
  return p;
}

}  // namespace

SameMesh same_mesh_kind(const core::Mesh& a, const core::Mesh& b) {
  if (same_tables(a, b)) return SameMesh::FormattingOnly;
  if (a.vertex_count() != b.vertex_count() || a.face_count() != b.face_count() || a.polylines.size() != b.polylines.size() ||
      a.material_libraries != b.material_libraries)
    return SameMesh::No;
  // The same faces by exact identity (objects/MeshRecords.h), as multisets.
  objects::MeshDelta d = objects::compute_delta(&a, b, std::nullopt, 0);
  if (d.faces_added || d.faces_deleted) return SameMesh::No;
  if (a.positions == b.positions) return SameMesh::FaceOrder;
  return sorted_positions(a) == sorted_positions(b) ? SameMesh::VertexOrder : SameMesh::No;
}

uint64_t stored_face_count(const ObjectStore& store, const objects::ObjectId& delta) {
  objects::DeltaSummary s = store.delta_summary(delta);
  return s.parent.faces + s.faces_added - s.faces_deleted;
}

PathChange compare_entries(MeshChain& chain, const std::string& path, const std::optional<FileEntry>& a,
                           const std::optional<FileEntry>& b) {
  PathChange c;
  c.path = path;
  c.old_entry = a;
  c.new_entry = b;
  c.kind = !a ? PathChange::Kind::Added : !b ? PathChange::Kind::Deleted : PathChange::Kind::Modified;
  bool old_mesh = a && a->kind == EntryKind::Mesh, new_mesh = b && b->kind == EntryKind::Mesh;
  c.mesh = old_mesh || new_mesh;
  if (!c.mesh) return c;
  // Reading only delta prefixes where possible keeps log --stat cheap on big meshes.
  const ObjectStore& store = chain.store();
  if (old_mesh && !new_mesh) {
    c.faces_deleted = stored_face_count(store, a->id);
  } else if (!old_mesh && new_mesh) {
    c.faces_added = stored_face_count(store, b->id);
  } else if (a->content != b->content) {
    objects::DeltaSummary s = store.delta_summary(b->id);
    if (s.base == a->id) {
      c.faces_added = s.faces_added;
      c.faces_deleted = s.faces_deleted;
    } else {
      auto old_mesh_data = chain.load(a->id);
      auto new_mesh_data = chain.load(b->id);
      objects::MeshDelta d = objects::compute_delta(old_mesh_data.get(), *new_mesh_data, std::nullopt, 0);
      c.faces_added = d.faces_added;
      c.faces_deleted = d.faces_deleted;
    }
  }
  return c;
}

namespace {

// Pairs each added path with the deleted one it was renamed from (RenameDetection.h's
// rule), as git's status and log do; the pair becomes one Renamed change.
void pair_renames(MeshChain& chain, const FlatTree& a, const FlatTree& b, std::vector<PathChange>& changes) {
  bool added = false, deleted = false;
  for (const PathChange& c : changes) {
    added |= c.kind == PathChange::Kind::Added;
    deleted |= c.kind == PathChange::Kind::Deleted;
  }
  if (!added || !deleted) return;
  std::set<std::string> taken;
  for (PathChange& c : changes) {
    if (c.kind != PathChange::Kind::Added) continue;
    std::optional<std::string> from = rename_source(chain, a, b, c.path);
    if (!from || !taken.insert(*from).second) continue;
    c = compare_entries(chain, c.path, a.at(*from), b.at(c.path));
    c.kind = PathChange::Kind::Renamed;
    c.from = *from;
  }
  std::erase_if(changes, [&](const PathChange& c) { return c.kind == PathChange::Kind::Deleted && taken.count(c.path); });
}

}  // namespace

std::vector<PathChange> compare_trees(MeshChain& chain, const FlatTree& a, const FlatTree& b) {
  std::vector<PathChange> out;
  auto ia = a.begin(), ib = b.begin();
  while (ia != a.end() || ib != b.end()) {
    if (ib == b.end() || (ia != a.end() && ia->first < ib->first)) {
      out.push_back(compare_entries(chain, ia->first, ia->second, std::nullopt));
      ++ia;
    } else if (ia == a.end() || ib->first < ia->first) {
      out.push_back(compare_entries(chain, ib->first, std::nullopt, ib->second));
      ++ib;
    } else {
      if (!(ia->second == ib->second)) out.push_back(compare_entries(chain, ia->first, ia->second, ib->second));
      ++ia;
      ++ib;
    }
  }
  pair_renames(chain, a, b, out);
  return out;
}

}  // namespace mvcs::vcs
