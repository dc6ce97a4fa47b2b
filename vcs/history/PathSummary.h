// `mvcs summarize` / `mvcs log --summarize`: the 3DFlow summary of one mesh path,
// straight from the stored face deltas (vcs/history/MeshHistory.h), no re-diffing.
//
// The history is the first-parent chain of commits that change the path, oldest first;
// index i of every level refers to commits[i]. The result owns everything it refers to.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/depgraph/Delta.h"
#include "core/depgraph/FaceInstances.h"
#include "core/depgraph/StepStats.h"
#include "core/depgraph/Summarize.h"
#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct PathSummary {
  std::string path;
  std::vector<objects::ObjectId> commits;  // oldest first
  std::vector<std::string> subjects;       // first line of each commit's message
  std::vector<core::depgraph::Delta> deltas;  // one per commit, input units
  core::depgraph::FaceInstances faces;
  core::depgraph::Summary summary;

  // The steps of the level with `steps` steps (clamped to 1..commits).
  std::vector<std::vector<uint32_t>> level(size_t steps) const;
  core::depgraph::StepStats stats(const std::vector<uint32_t>& step) const;

  // Spatial filtering (ch. 2.5, 3.5, core/depgraph/SpatialFilter.h): the face instances
  // within `radius` of `point` (input units), and whether a step adds or deletes one of
  // them (the faces the merged step changes, after cancels).
  std::vector<uint32_t> faces_near(const std::array<double, 3>& point, double radius) const;
  bool touches(const std::vector<uint32_t>& step, const std::vector<uint32_t>& near) const;
  // The radius `--touching X,Y,Z` uses when none is given: 5% of the diagonal of the
  // bounding box of every face in the history.
  double default_radius() const;
};

// The history's deltas and faces without the summary (`summary` stays empty).
PathSummary path_deltas(Repository& repo, const std::string& path, const std::string& revision = "HEAD");

// The one mesh path of `revision`'s tree, for commands whose path may be left out.
// Raises Error(BadInput) when there is none or more than one.
std::string only_mesh_path(Repository& repo, const std::string& revision = "HEAD");

// Raises Error(BadRevision) for a bad revision, Error(NotFound) if the path never was a
// mesh in that history.
PathSummary summarize_path(Repository& repo, const std::string& path, const std::string& revision = "HEAD",
                           const core::depgraph::SummaryOptions& options = {});

}  // namespace mvcs::vcs
