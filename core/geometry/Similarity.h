// A similarity transform of 3D space, x -> scale * R x + t, where R is orthogonal
// (a rotation, or a rotation composed with a reflection when det R = -1): what an
// exporter's axis swap, a unit change, a handedness flip or a re-orientation does to a
// whole asset or to one part of it.
//
// Contract
// - Plain data; `apply` is exact IEEE arithmetic in a fixed order (row by row, then t),
//   so the same transform of the same point gives the same bits on every core.
// - fit_similarity is Umeyama's least-squares estimate (Eigen::umeyama with scaling),
//   extended to reflections: with allow_reflection it also fits the mirrored problem and
//   keeps whichever leaves the smaller residual. Fewer than 3 pairs, or points that span
//   no plane, give nullopt. Points must be finite.
// - Units: t and residuals are in the target's units; scale is target units per source
//   unit. Thread-safe (pure functions).
#pragma once

#include <array>
#include <optional>
#include <span>

#include "core/geometry/Vec3.h"

namespace mvcs::core::geometry {

struct Similarity {
  std::array<std::array<double, 3>, 3> rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // orthogonal, rows
  double scale = 1;
  Vec3 translation{0, 0, 0};

  Vec3 apply(const Vec3& p) const {
    Vec3 q;
    for (int r = 0; r < 3; ++r)
      q[r] = scale * (rotation[r][0] * p[0] + rotation[r][1] * p[1] + rotation[r][2] * p[2]) + translation[r];
    return q;
  }
  // R n, for directions (normals); no scale, no translation.
  Vec3 turn(const Vec3& n) const {
    Vec3 q;
    for (int r = 0; r < 3; ++r) q[r] = rotation[r][0] * n[0] + rotation[r][1] * n[1] + rotation[r][2] * n[2];
    return q;
  }
  bool mirrored() const;  // det R < 0
  // The 4x4 matrix of the transform, row-major.
  std::array<double, 16> matrix() const;
};

// How a transform reads to a person: a mirror in one coordinate (mirror_axis 0, 1, 2 for
// x, y, z; -1 for none) when R is a reflection, the one that leaves the smallest turn;
// then R's turn of `degrees` about the unit `axis`; then the scale and the translation.
// degrees is in [0, 180]; axis is (1,0,0) when degrees is 0.
struct SimilarityReading {
  int mirror_axis = -1;
  double degrees = 0;
  Vec3 axis{1, 0, 0};
  double scale = 1;
  Vec3 translation{0, 0, 0};
};
SimilarityReading read_similarity(const Similarity& s);

// The least-squares similarity taking from[i] to to[i] (same length).
std::optional<Similarity> fit_similarity(std::span<const Vec3> from, std::span<const Vec3> to,
                                         bool allow_reflection = true);

// Whether s is the identity within `tolerance` of a point at distance `extent` from the
// origin (turn, scale and translation together).
bool is_identity(const Similarity& s, double extent, double tolerance);

}  // namespace mvcs::core::geometry
