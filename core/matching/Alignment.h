// Alignment before matching: whether the derivative `b` is the original `a`, or each
// connected part of it, under a similarity transform (a turn, a uniform scale, a
// reflection, a translation): an exporter's axis swap or handedness flip, a unit change
// (x0.01, x2.54, x100 ...), a re-oriented asset, a part moved as a rigid piece. The
// thesis's matching assumes one frame; this finds the frame, so that matching in it
// sees the edit rather than the move.
//
// How, for each connected part of `a` (vertices joined by faces) that has no
// bit-identical anchor in `b`:
//  1. Vertices are coloured by their connectivity alone (ColourRefinement.h), which no
//     transform changes.
//  2. A hypothesis starts from one vertex pair of equal colour (colours unique on both
//     sides first) and grows a small local correspondence through neighbours of equal
//     colour whose adjacency agrees; the similarity that fits it best
//     (geometry::fit_similarity, reflections allowed) is the hypothesis.
//  3. Hypotheses are voted on by how many of the part's sampled vertices they carry to
//     within `inlier_tolerance` of a vertex of `b`; the winner is refined on every vertex
//     it carries (least squares again) and kept if it carries `min_coverage` of the part.
// Parts that share one transform share one entry; when one transform carries every part,
// the alignment is "whole".
//
// Parts with at least `anchored_share` of their sampled vertices at bit-identical
// positions in `b` are left where they are (no alignment is looked for), so a diff that
// needs none pays one hash of b's positions and one pass over a's parts.
//
// Units: tolerances are relative to the diagonal of b's bounding box. Deterministic
// (fixed pseudo-random seeds); pure; `threads` only speeds it up.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/Mesh.h"
#include "core/distance/MeshGraph.h"
#include "core/geometry/Similarity.h"

namespace mvcs::core::matching {

struct AlignOptions {
  bool enabled = true;
  int colour_rounds = 4;           // ring radius a colour sees
  int hypotheses = 96;             // per part
  size_t vote_sample = 256;        // vertices of a part each hypothesis is voted on by
  double inlier_tolerance = 1e-4;  // of b's diagonal: a vertex carried this close to one of b's
  // Of b's diagonal: an aligned vertex this close to one of b's takes that vertex's
  // position, so floating-point round-off of the transform is no move.
  double snap_tolerance = 1e-7;
  double min_coverage = 0.5;    // share of a part's vertices the transform must carry onto b's
  double anchored_share = 0.2;  // share of bit-identical vertices that leaves a part in place
  unsigned threads = 2;
};

struct PartTransform {
  geometry::Similarity transform;
  uint32_t parts = 0;     // connected parts of `a` under it
  uint32_t vertices = 0;  // their vertices
  double coverage = 0;    // share of those vertices carried onto vertices of b (snap tolerance)
};

struct Alignment {
  std::vector<PartTransform> transforms;  // distinct transforms, most vertices first
  std::vector<int32_t> vertex_transform;  // per vertex of a: index into transforms, or -1 (left in place)
  bool whole = false;                     // transforms[0] moves every vertex of a

  bool empty() const { return transforms.empty(); }
};

// Finds the alignment of a to b. Corner indices must be valid (graphs built by
// distance::build_mesh_graph). Empty when options.enabled is false or nothing moved as
// a similarity.
Alignment find_alignment(const distance::MeshGraph& a, const distance::MeshGraph& b, const AlignOptions& options = {});

// `a` with its positions (and normal pool entries, turned) under the alignment, each
// aligned position within snap tolerance of a vertex of b replaced by that vertex's
// exact position. Everything else is a's. `a` must be the mesh `ga` was built from.
Mesh aligned_mesh(const distance::MeshGraph& ga, const distance::MeshGraph& b, const Alignment& alignment,
                  const AlignOptions& options = {});

}  // namespace mvcs::core::matching
