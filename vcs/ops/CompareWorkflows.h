// `mvcs compare REF... --path P` (issue 16): CrossComp (core/crosscomp/CrossComp.h) over
// workflows stored as branches, as `import-sequence --branch` makes them.
//
// Each workflow is the first-parent chain of its ref from the first commit that has the
// path to the ref's tip (oldest first): one snapshot per commit, a commit that left the
// mesh as it was repeating the snapshot before it. The first ref is the reference (the
// tutorial's author).
//
// The result is cached: an object holding the labels and the matrix, named in the State
// table by a key over the path, every workflow's commits and every option that changes
// the result (not threads), so it is reachable (gc keeps it, fsck checks it) and a second
// comparison of the same workflows reads it instead of computing. A cache entry that does
// not decode is computed again and replaced. Below it, every matching (consecutive
// snapshots, finals, matches along the way) is kept too (vcs/ops/StoredMatches.h), so a
// workflow that gained a commit, or a comparison with one more workflow, reuses all the
// matchings it shares with earlier comparisons.
//
// Errors (the repository is left as it was): Error(BadInput) for fewer than two refs or a
// path that is not a mesh path or not a mesh in some commit; Error(BadRevision) for an
// unknown ref; Error(NotFound) for a ref whose tip lacks the path.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/crosscomp/CrossComp.h"
#include "core/geometry/Vec3.h"
#include "objects/ObjectId.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct CompareOptions {
  std::vector<std::string> refs;  // revisions; the first is the reference
  std::string path;               // repo path of the mesh; "": the reference tip's only mesh
  core::crosscomp::CrossCompOptions crosscomp;
  bool use_cache = true;          // false: compute, and neither read nor write the cache
  // `--touching X,Y,Z[:R]`: also find each workflow's commits that touch the region
  // (core/crosscomp/Touching.h); radius unset: default_touch_radius.
  struct Region {
    core::geometry::Vec3 point{};
    std::optional<double> radius;
  };
  std::optional<Region> touching;
};

struct ComparedWorkflow {
  std::string ref;
  std::vector<objects::ObjectId> commits;  // oldest first
  // Per commit: the operation that made it ("extrude (topo_a)", the last of the commit's
  // recorded operations), or its message's subject when it recorded none.
  std::vector<std::string> operations;
};

struct WorkflowComparison {
  std::string path;  // the one compared (options.path, or the one found)
  std::vector<ComparedWorkflow> workflows;
  core::crosscomp::Comparison result;  // rows: the workflows' commits concatenated in order
  bool from_cache = false;
  // Computed afresh (not from_cache): the matchings read from the repository and those
  // computed and kept there (both 0 without the cache).
  size_t matchings_reused = 0, matchings_computed = 0;
  // With options.touching: per workflow, indices into its commits, ascending; the radius used.
  std::vector<std::vector<size_t>> touching;
  double touching_radius = 0;
};

// Reports its stages to `progress` (optional): loading, matching, comparing.
WorkflowComparison compare_workflows(Repository& repo, const CompareOptions& options, Progress* progress = nullptr);

}  // namespace mvcs::vcs
