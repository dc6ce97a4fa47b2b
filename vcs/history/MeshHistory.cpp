#include "vcs/history/MeshHistory.h"

#include <algorithm>

#include "objects/MeshDelta.h"
#include "objects/MeshRecords.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {
using objects::ObjectId;

namespace {

FaceSet face_set(const core::Mesh& m, std::vector<uint32_t> faces) {
  FaceSet s;
  s.faces = std::move(faces);
  for (uint32_t f : s.faces) {
    s.keys.push_back(objects::record_key(objects::face_record(m, f)));
    for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) {
      const double* p = &m.positions[3 * size_t(m.corner_vertices[c])];
      s.corners.push_back({p[0], p[1], p[2]});
    }
    s.offsets.push_back(uint32_t(s.corners.size()));
  }
  return s;
}

}  // namespace

std::vector<MeshHistoryStep> mesh_history(Repository& repo, const std::string& path, const std::string& revision) {
  RepoTransaction t(repo, false);
  // First-parent chain, newest first, then reversed.
  std::vector<std::pair<ObjectId, std::optional<FileEntry>>> chain;
  std::optional<ObjectId> cur = resolve_commit(t.store, t.refs, revision);
  while (cur) {
    objects::Commit c = t.store.commit(*cur);
    FlatTree files = read_flat_tree(t.store, c.tree);
    auto it = files.find(path);
    chain.emplace_back(*cur, it == files.end() ? std::nullopt : std::optional(it->second));
    cur = c.parents.empty() ? std::nullopt : std::optional(c.parents[0]);
  }
  std::reverse(chain.begin(), chain.end());

  std::vector<MeshHistoryStep> steps;
  std::optional<FileEntry> prev;
  std::shared_ptr<const core::Mesh> prev_mesh;
  for (const auto& [commit, entry] : chain) {
    bool is_mesh = entry && entry->kind == objects::EntryKind::Mesh;
    if (!is_mesh) {
      prev.reset();
      prev_mesh.reset();
      continue;
    }
    if (prev && prev->id == entry->id) continue;  // this commit did not change the path
    auto mesh = t.chain.load(entry->id);
    MeshHistoryStep step;
    step.commit = commit;
    step.delta = entry->id;
    step.faces = mesh->face_count();
    step.vertices = mesh->vertex_count();
    objects::MeshDelta d = t.store.delta(entry->id);
    bool stored = prev ? d.base == prev->id : !d.base;
    if (!stored) {
      // The version was stored against another base (a merge, a recreated path): derive
      // the step from the two meshes instead.
      d = objects::compute_delta(prev_mesh.get(), *mesh, prev ? std::optional(prev->id) : std::nullopt, 0);
      step.from_stored_delta = false;
    }
    step.added = face_set(*mesh, objects::added_faces(d));
    if (prev_mesh) step.deleted = face_set(*prev_mesh, objects::deleted_faces(d));
    steps.push_back(std::move(step));
    prev = entry;
    prev_mesh = mesh;
  }
  if (steps.empty()) throw Error(ErrorCode::NotFound, "'" + path + "' is not a mesh in the history of " + revision);
  return steps;
}

}  // namespace mvcs::vcs
