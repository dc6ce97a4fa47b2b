#include "vcs/history/PathChange.h"

#include "objects/MeshDelta.h"

namespace mvcs::vcs {
using objects::EntryKind;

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
  return out;
}

}  // namespace mvcs::vcs
