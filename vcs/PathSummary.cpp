#include "vcs/PathSummary.h"

#include "core/depgraph/Levels.h"
#include "vcs/MeshHistory.h"
#include "vcs/RepoTransaction.h"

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

PathSummary summarize_path(Repository& repo, const std::string& path, const std::string& revision,
                           const core::depgraph::SummaryOptions& options) {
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
  out.summary = core::depgraph::summarize(out.deltas, out.faces, options);
  return out;
}

}  // namespace mvcs::vcs
