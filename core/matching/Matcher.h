// Internal to core/matching: the state and steps of match_graphs (core/matching/MeshMatching.h,
// whose header describes the pipeline). One Matcher matches one pair of graphs, once; it
// holds references to both graphs and the options, which must outlive it. Not
// thread-safe; its steps run threads of their own where MatchOptions::threads allows.
// The steps are defined in MatcherFastPath.cpp (step 1), MatcherGreedy.cpp (step 2) and
// MeshMatching.cpp (the run, steps 3-4). Not an API: mvcs::core::matching::detail.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <thread>
#include <vector>

#include "core/matching/MeshMatching.h"

namespace mvcs::core::matching::detail {

// The distance core's terms the steps are written in.
using distance::adjacency_weight;
using distance::kUnmatchedCost;
using distance::normal_term;
using distance::position_term;
using distance::sorted_contains;
using geometry::distance;

struct Candidate {
  double priority;
  uint32_t fa, fb, rot;
  bool operator>(const Candidate& o) const {
    if (priority != o.priority) return priority > o.priority;
    if (fa != o.fa) return fa > o.fa;
    if (fb != o.fb) return fb > o.fb;
    return rot > o.rot;
  }
};
// Priority step per kept edge adjacency; larger than any spread of the thesis's costs.
constexpr double kSupportTier = 16;

// How far (in average edges) a vertex whose faces all changed may have moved.
constexpr double kLeftoverReach = 3;

// Runs fa(), fb() on two threads when allowed; both finish before it returns.
template <class A, class B>
void run_pair(unsigned threads, A&& fa, B&& fb) {
  if (threads < 2) {
    fa();
    fb();
    return;
  }
  std::jthread t(std::forward<B>(fb));  // joins even when fa() throws
  fa();
}

using CandidateHeap = std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>>;

class Matcher {
 public:
  Matcher(const MeshGraph& a, const MeshGraph& b, const MatchOptions& o);

  Matching run();

 private:
  // ---- fast path -------------------------------------------------------------------

  // Rotations r with position(a corner k) == position(b corner k + r) for every k.
  std::vector<uint32_t> position_rotations(uint32_t fa, uint32_t fb, uint32_t hint) const;

  void exact_faces();

  // Vertices no matched face placed, matched by bit-identical position; among twins at
  // one position the one whose neighbours' partners are its partner's neighbours wins.
  void exact_vertices();

  // Faces of a matched by the connectivity colours of their corners (ColourRefinement.h)
  // to the face of b whose corners have the same colours in the same cyclic order: where
  // that face is the only one, and, in parts of a with no anchor at all, the nearest of
  // a few (a symmetric mesh's mirror images) when it is clearly the nearest. Anchors that
  // need no geometry, for parts that moved, bent or were sculpted away from every
  // bit-identical position.
  void topology_seeds();

  // ---- greedy step ------------------------------------------------------------------

  // Whether matching fa to fb, with a corner k going to b corner k + rot, keeps every
  // vertex match one-to-one.
  bool consistent(uint32_t fa, uint32_t fb, uint32_t rot) const;

  // The greedy's priority for a consistent pair (lower is better), or nullopt when the
  // pair is not allowed or would not lower the edit distance.
  std::optional<double> evaluate(uint32_t fa, uint32_t fb, uint32_t rot, double wg) const;

  // The largest move of a corner relative to the face's centroid, over the face's mean
  // edge length.
  double shape_change(uint32_t fa, uint32_t fb, uint32_t rot) const;

  void assign(uint32_t fa, uint32_t fb, uint32_t rot, CandidateHeap* grow);

  // Pairs for the unmatched face fa that agree with one of its matched corners.
  void push_candidates(uint32_t fa, CandidateHeap& heap) const;

  // Pops candidates best first, re-costing each (neighbours matched since it was pushed
  // change its cost) and accepting it when its current cost is still the best.
  // Rigid-move seeds (`anchors`) keep their own ranking, most shared translation first, and
  // are as certain as the fast path: backtracking never undoes them.
  void drain(CandidateHeap& heap, CandidateHeap& grow, bool anchors = false);

  // Seeds: for each unmatched face, its best pair among the knn nearest unmatched faces
  // of the other mesh. Costed in parallel, merged in face order.
  std::vector<Candidate> seeds() const;

  // Seeds for rigid moves: pairs of unmatched faces with the same shape up to
  // translation (found by hashing, not searching), the most shared translation first.
  std::vector<Candidate> translated_seeds() const;

  void greedy(double wg);

  size_t matched_faces() const;

  // ---- backtracking -----------------------------------------------------------------

  static std::vector<uint32_t> connected_components(const MeshGraph& g);

  void backtrack(double ratio);

  // ---- leftovers --------------------------------------------------------------------

  // Vertices no face match placed, paired after the greedy step: first by a rigidly
  // moved part's translation, then the cheapest of the knn nearest within
  // kLeftoverReach when that saves at least half of the pair's unmatched cost.
  void match_leftover_vertices();

  // The distinct translations of rigid-move seeds (few: one per moved part).
  void remember_translation(uint32_t fa, uint32_t fb);

  const MeshGraph& a_;
  const MeshGraph& b_;
  const MatchOptions& o_;
  double scale_ = 1;
  double wg_ = 1;
  bool free_pass_ = false;  // MatchOptions::final_free_pass's pass: no turn limits
  std::vector<int32_t> va_, vb_, fa_, fb_;
  std::vector<uint8_t> face_exact_, vertex_exact_;
  std::vector<uint32_t> components_;
  std::vector<Vec3> translations_;
};

}  // namespace mvcs::core::matching::detail
