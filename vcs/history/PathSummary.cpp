#include "vcs/history/PathSummary.h"

#include "core/depgraph/Levels.h"
#include "core/depgraph/SpatialFilter.h"
#include "core/geometry/Box.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/history/MeshHistory.h"
#include "vcs/repo/Revision.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {

namespace {

core::depgraph::DeltaFaces delta_faces(FaceSet&& s) {
  core::depgraph::DeltaFaces d;
  d.keys.reserve(s.keys.size());
  for (const auto& k : s.keys) d.keys.push_back({k.low, k.high});
  d.offsets = std::move(s.offsets);
  d.corners = std::move(s.corners);
  return d;
}

}  // namespace

std::vector<std::vector<uint32_t>> PathSummary::level(size_t steps) const {
  return core::depgraph::level(summary, steps);
}

core::depgraph::StepStats PathSummary::stats(const std::vector<uint32_t>& step) const {
  return core::depgraph::step_stats(deltas, faces, step);
}

PathSummary path_deltas(Repository& repo, const std::string& path, const std::string& revision) {
  PathSummary out;
  out.path = path;
  auto steps = mesh_history(repo, path, revision);
  {
    RepoTransaction t(repo, false);
    for (const auto& s : steps) {
      std::string msg = t.store.commit(s.commit).message;
      out.subjects.push_back(msg.substr(0, msg.find('\n')));
    }
  }
  for (auto& s : steps) {
    out.commits.push_back(s.commit);
    core::depgraph::Delta d;
    d.added = delta_faces(std::move(s.added));
    d.deleted = delta_faces(std::move(s.deleted));
    out.deltas.push_back(std::move(d));
  }
  out.faces = core::depgraph::resolve_faces(out.deltas);
  out.summary.deltas = out.deltas.size();
  return out;
}

PathSummary summarize_path(Repository& repo, const std::string& path, const std::string& revision,
                           const core::depgraph::SummaryOptions& options) {
  PathSummary out = path_deltas(repo, path, revision);
  out.summary = core::depgraph::summarize(out.deltas, out.faces, options);
  return out;
}

std::vector<uint32_t> PathSummary::faces_near(const std::array<double, 3>& point, double radius) const {
  return core::depgraph::faces_near(deltas, faces, point, radius);
}

bool PathSummary::touches(const std::vector<uint32_t>& step, const std::vector<uint32_t>& near) const {
  return core::depgraph::step_changes_any(faces, step, near);
}

double PathSummary::default_radius() const {
  core::geometry::Box box;
  for (const auto& d : deltas)
    for (const auto* fs : {&d.added, &d.deleted})
      for (const auto& c : fs->corners) box.add(c);
  return 0.05 * box.diagonal();
}

std::string only_mesh_path(Repository& repo, const std::string& revision) {
  RepoTransaction t(repo, false);
  FlatTree files = read_flat_tree(t.store, t.store.commit(resolve_commit(t.store, t.refs, revision)).tree);
  std::vector<std::string> meshes;
  for (const auto& [p, e] : files)
    if (e.kind == objects::EntryKind::Mesh) meshes.push_back(p);
  if (meshes.size() != 1)
    throw Error(ErrorCode::BadInput, meshes.empty() ? "no mesh in " + revision + " to summarize"
                                                    : "name the mesh to summarize after -- (" +
                                                          std::to_string(meshes.size()) + " meshes in " + revision + ")");
  return meshes.front();
}

}  // namespace mvcs::vcs
