#include "core/geometry/Similarity.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

namespace mvcs::core::geometry {
namespace {

using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

Similarity from_eigen(const Eigen::Matrix3d& scaled_rotation, const Eigen::Vector3d& t) {
  Similarity s;
  s.scale = scaled_rotation.col(0).norm();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s.rotation[r][c] = scaled_rotation(r, c) / s.scale;
    s.translation[r] = t(r);
  }
  return s;
}

double residual(const Similarity& s, std::span<const Vec3> from, std::span<const Vec3> to) {
  double sum = 0;
  for (size_t i = 0; i < from.size(); ++i) sum += distance2(s.apply(from[i]), to[i]);
  return sum;
}

}  // namespace

bool Similarity::mirrored() const {
  const auto& r = rotation;
  double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
               r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  return det < 0;
}

std::array<double, 16> Similarity::matrix() const {
  std::array<double, 16> m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[4 * r + c] = scale * rotation[r][c];
    m[4 * r + 3] = translation[r];
  }
  m[15] = 1;
  return m;
}

SimilarityReading read_similarity(const Similarity& s) {
  SimilarityReading out;
  out.scale = s.scale;
  out.translation = s.translation;
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = s.rotation[i][j];
  Eigen::AngleAxisd turn(r);
  if (s.mirrored()) {
    // R = R' M with M mirroring one coordinate: the M that leaves the smallest turn R'
    // (a pure mirror in z reads as that, not as a mirror in x and a half turn).
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3d proper = r;
      proper.col(k) = -proper.col(k);
      Eigen::AngleAxisd t(proper);
      if (out.mirror_axis < 0 || t.angle() < turn.angle() - 1e-12) out.mirror_axis = k, turn = t;
    }
  }
  out.degrees = turn.angle() * 180 / M_PI;
  if (out.degrees > 1e-9) out.axis = {turn.axis()(0), turn.axis()(1), turn.axis()(2)};
  return out;
}

std::optional<Similarity> fit_similarity(std::span<const Vec3> from, std::span<const Vec3> to,
                                         bool allow_reflection) {
  const Eigen::Index n = static_cast<Eigen::Index>(from.size());
  if (n < 3 || to.size() != from.size()) return std::nullopt;
  Matrix3Xd src(3, n), dst(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r) {
      src(r, i) = from[static_cast<size_t>(i)][r];
      dst(r, i) = to[static_cast<size_t>(i)][r];
    }
  // Points on one line (or one point) leave the turn about that line undetermined.
  Matrix3Xd centred = src.colwise() - src.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred * centred.transpose());
  const auto& sv = svd.singularValues();
  if (!(sv(0) > 0) || !(sv(1) > 1e-18 * sv(0))) return std::nullopt;

  Eigen::Matrix4d proper = Eigen::umeyama(src, dst, true);
  Similarity best = from_eigen(proper.topLeftCorner<3, 3>(), proper.topRightCorner<3, 1>());
  if (!std::isfinite(best.scale) || !(best.scale > 0)) return std::nullopt;
  if (!allow_reflection) return best;
  Matrix3Xd mirrored_src = src;
  mirrored_src.row(0) = -mirrored_src.row(0);
  Eigen::Matrix4d m = Eigen::umeyama(mirrored_src, dst, true);
  Eigen::Matrix3d linear = m.topLeftCorner<3, 3>();
  linear.col(0) = -linear.col(0);
  Similarity mirror = from_eigen(linear, m.topRightCorner<3, 1>());
  // Points in one plane fit a turn and its mirror image equally: the turn wins a tie.
  const double spread = (dst.colwise() - dst.rowwise().mean()).squaredNorm();
  if (std::isfinite(mirror.scale) && mirror.scale > 0 &&
      residual(mirror, from, to) < residual(best, from, to) - 1e-9 * spread)
    best = mirror;
  return best;
}

bool is_identity(const Similarity& s, double extent, double tolerance) {
  double deviation = std::abs(s.scale - 1) * extent + norm(s.translation);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) deviation += std::abs(s.rotation[r][c] - (r == c ? 1 : 0)) * extent;
  return deviation <= tolerance;
}

}  // namespace mvcs::core::geometry
