// CrossComp (thesis ch. 5.5): comparing workflows of several artists who did one task.
//
// A workflow is its snapshots in time order. Its faces are labelled:
//  - intra-correspondence: a face gets a new label where it is created and keeps it
//    through every snapshot where it survives, as the matching core
//    (core/matching/MeshMatching.h) pairs each snapshot with the one before (its fast path
//    is exact face identity; its greedy step carries moved and reshaped faces); a face
//    the matching leaves new that is exactly where a face of an earlier snapshot was
//    (an undo, a move back) takes that face's label again;
//  - inter-correspondence: each workflow's final snapshot is matched to the reference's
//    (workflow 0's) final with the thesis's modified matching (MatchOptions::
//    absolute_normals, ::final_free_pass), and matched faces' labels become one global
//    label; so do the labels of faces at bit-identical positions in two workflows
//    (identical snapshots, such as a shared starting cube, are at distance 0);
//  - beyond the thesis, along the way: snapshots at the same point of the task
//    (core/crosscomp/TimelineAlignment.h) are matched the same way wherever either side
//    has created faces since the last such match, and their faces' labels are joined
//    unless that would give one global label two faces' labels of one workflow. Faces an
//    artist creates and later rebuilds or deletes then still correspond midway, which is
//    what cross-workflow scrubbing and the distances between midway states need.
// The snapshot edit distance of any two snapshots is the mesh edit distance's face terms
// over those labels, divided by the two snapshots' total face count
// (distance::snapshot_distances, with |n.n'| and one unit edge for all pairs: the average
// edge over all the snapshots).
//
// Pure functions over plain data. Meshes are not owned and must outlive the calls; their
// corner indices must be valid (core::mesh_problem() is empty). Deterministic: results do
// not depend on `threads`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/Mesh.h"
#include "core/distance/EditDistance.h"
#include "core/distance/MeshGraph.h"
#include "core/matching/MeshMatching.h"

namespace mvcs::core::crosscomp {

struct CrossCompOptions {
  // Between consecutive snapshots of one workflow: MeshGit's matching as it is.
  matching::MatchOptions intra = intra_defaults();
  // Finals to the reference's final: with the thesis's footnote-1 changes.
  matching::MatchOptions inter = inter_defaults();
  // The snapshot edit distance: face terms only, |n.n'|, thesis weights (all 1).
  distance::EditDistanceOptions distance = distance_defaults();
  // Match snapshots at the same point of the task, not only the finals (see above);
  // false is the thesis's CrossComp.
  bool align_timelines = true;
  // At most this many of those matches per workflow, evenly spaced (each is a full
  // matching of two different meshes: the cost of long workflows).
  size_t max_aligned_matches = 200;
  unsigned threads = 2;  // for the matchings and the matrix

  static matching::MatchOptions intra_defaults() {
    matching::MatchOptions o;
    o.threads = 1;  // workflows run on threads of their own
    return o;
  }
  static matching::MatchOptions inter_defaults() {
    matching::MatchOptions o = intra_defaults();
    o.absolute_normals = true;
    o.final_free_pass = true;
    return o;
  }
  static distance::EditDistanceOptions distance_defaults() {
    distance::EditDistanceOptions o;
    o.faces_only = true;
    o.absolute_normals = true;
    o.threads = 1;  // the matrix runs pairs in parallel instead
    return o;
  }
};

// One workflow's snapshots, oldest first (not owned). The same pointer twice in a row
// is an unchanged snapshot (a commit that changed no face), and costs nothing to label.
struct Workflow {
  std::vector<const Mesh*> snapshots;
};

struct Labels {
  // label[w][s][f]: the label of face f of snapshot s of workflow w. Labels are dense
  // ids; the first `global` are shared by two or more workflows, the rest are local.
  std::vector<std::vector<std::vector<uint32_t>>> label;
  size_t global = 0, local = 0;
};

// The workflows' snapshots as the cores read them: each distinct mesh's graph
// (distance::build_mesh_graph) built once, on `threads` threads; an unchanged snapshot
// (the same pointer twice in a row) shares its predecessor's. Owns the graphs; the
// meshes must outlive it.
class WorkflowGraphs {
 public:
  WorkflowGraphs(const std::vector<Workflow>& workflows, unsigned threads);
  size_t workflows() const { return at_.size(); }
  size_t snapshots(size_t w) const { return at_[w].size(); }
  const distance::MeshGraph& at(size_t w, size_t s) const { return *at_[w][s]; }
  // Whether snapshot s (>= 1) of workflow w is its predecessor unchanged.
  bool unchanged(size_t w, size_t s) const { return at_[w][s] == at_[w][s - 1]; }
  // Every distinct graph once.
  const std::vector<distance::MeshGraph>& distinct() const { return graphs_; }

 private:
  std::vector<distance::MeshGraph> graphs_;
  std::vector<std::vector<const distance::MeshGraph*>> at_;
};

// The faces of snapshot s (>= 1) of workflow w paired with those of the one before: for
// each face, its face in snapshot s-1 or distance::kUnmatched. One step of the
// intra-correspondence; intra_steps has them all (steps[0] empty).
std::vector<int32_t> intra_step(const WorkflowGraphs& g, size_t w, size_t s, const CrossCompOptions& options);
std::vector<std::vector<int32_t>> intra_steps(const WorkflowGraphs& g, size_t w, const CrossCompOptions& options);

// For each face of workflow w's final snapshot, the face of the reference's final
// (workflow 0's) it corresponds to, or kUnmatched.
std::vector<int32_t> inter_final(const WorkflowGraphs& g, size_t w, const CrossCompOptions& options);

// Snapshot `snapshot` of a workflow matched to snapshot `reference_snapshot` of the
// reference: for each of its faces, the reference's face or kUnmatched.
struct AlignedMatch {
  size_t reference_snapshot = 0, snapshot = 0;
  std::vector<int32_t> face_to_reference;
};

// Where workflow w is matched to the reference along the way (see above), given both
// workflows' intra_steps: pairs (reference snapshot, w's snapshot) in time order, at
// most options.max_aligned_matches. Matching each with options.inter gives the
// AlignedMatch.
std::vector<std::pair<size_t, size_t>> aligned_places(const WorkflowGraphs& g, size_t w,
                                                      const std::vector<std::vector<int32_t>>& reference_steps,
                                                      const std::vector<std::vector<int32_t>>& steps,
                                                      const CrossCompOptions& options);

// What label_faces joins: per workflow, its intra_steps; its final matched to the
// reference's (inter_final; finals[0] is ignored); and its matches along the way
// (at aligned_places; may be empty, and aligned[0] is ignored).
struct Correspondences {
  std::vector<std::vector<std::vector<int32_t>>> steps;
  std::vector<std::vector<int32_t>> finals;
  std::vector<std::vector<AlignedMatch>> aligned;
};

// The face labels (see above); `threads` for the position hashes.
Labels label_faces(const WorkflowGraphs& g, const Correspondences& correspondences, unsigned threads = 2);

// The n x n matrix (row-major, n = all snapshots, workflows concatenated in order) of
// regularized snapshot edit distances: symmetric, zero on the diagonal, >= 0. Labels
// must be unique within each snapshot (label_faces' are).
// How far a long comparison is: a stage and its total, then how many of it are done.
// Called from the calling thread only.
class CompareProgress {
 public:
  virtual ~CompareProgress() = default;
  virtual void stage(std::string_view what, uint64_t total) = 0;
  virtual void advance(uint64_t done) = 0;
};

std::vector<double> distance_matrix(const WorkflowGraphs& g, const Labels& labels, const CrossCompOptions& options,
                                    CompareProgress* progress = nullptr);

struct Comparison {
  Labels labels;
  std::vector<size_t> first;     // row of each workflow's first snapshot, and n at the end
  std::vector<double> distance;  // distance_matrix
  size_t size() const { return first.back(); }
  double at(size_t i, size_t j) const { return distance[i * size() + j]; }
  size_t workflow_of(size_t row) const;
  // Cross-workflow scrubbing (thesis ch. 5.6): for each snapshot of workflow `from`, the
  // row of workflow `to`'s snapshot at the same point of the task. The thesis snaps to
  // the nearest snapshot (the lowest distance); mvcs takes the nearest among those
  // aligned with it on the monotone alignment of the two timelines of least summed
  // distance (align_timelines over this matrix), so scrubbing never runs backwards:
  // artists' own magnitudes (one scales a part up where the author scaled it down) make
  // the state before an edit nearer than the state after it, and the plain nearest
  // snapshot then jumps back and forth. Non-decreasing; O(n m) for workflows of n and
  // m snapshots.
  std::vector<size_t> scrub(size_t from, size_t to) const;
  // scrub() of row i's workflow, for row i.
  size_t closest(size_t i, size_t w) const;
  // For each snapshot of workflow w, the distance to its scrub() partner in `to`.
  std::vector<double> closest_distances(size_t w, size_t to) const;
  // The `count` largest spikes of closest_distances(w, to) (indices into workflow w, local
  // maxima above 0, largest first, the earliest of equals).
  std::vector<size_t> spikes(size_t w, size_t to, size_t count) const;
};

// A snapshot of one of the workflows compared.
struct SnapshotRef {
  size_t workflow = 0, snapshot = 0;
};

// Matchings kept from one comparison to the next (the caller's store; `mvcs compare`
// keeps them in the repository, keyed by the two meshes): compare_workflows asks for
// every matching it needs before computing it, and hands over every one it computed,
// both from the calling thread. `inter`: matched with CrossCompOptions::inter (across
// workflows) rather than ::intra. A map found is used only if it fits the two snapshots
// (one entry per face of b, distinct faces of a or kUnmatched); else it is recomputed.
class MatchCache {
 public:
  virtual ~MatchCache() = default;
  // face_b_to_a of b matched to a, if kept.
  virtual std::optional<std::vector<int32_t>> find(SnapshotRef a, SnapshotRef b, bool inter) = 0;
  virtual void keep(SnapshotRef a, SnapshotRef b, bool inter, const std::vector<int32_t>& face_b_to_a) = 0;
};

// All of the above, with the matchings from `cache` where it has them, telling
// `progress` (both optional). Needs at least one workflow, each with at least one
// snapshot (std::invalid_argument otherwise).
Comparison compare_workflows(const std::vector<Workflow>& workflows, const CrossCompOptions& options = {},
                             MatchCache* cache = nullptr, CompareProgress* progress = nullptr);

}  // namespace mvcs::core::crosscomp
