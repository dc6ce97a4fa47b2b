#include "core/matching/ElementChange.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <string_view>

namespace mvcs::core::matching {
namespace {

bool is_colour(std::string_view name) {
  static constexpr std::array<std::string_view, 13> kNames = {
      "red", "green", "blue", "alpha", "r", "g", "b", "a", "color", "colour",
      "diffuse_red", "diffuse_green", "diffuse_blue"};
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

// Vertex columns that hold a normal or a texcoord (PLY's and common exporters' names).
bool is_normal(std::string_view name) {
  static constexpr std::array<std::string_view, 6> kNames = {"nx", "ny", "nz", "normal_x", "normal_y", "normal_z"};
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

bool is_texcoord(std::string_view name) {
  static constexpr std::array<std::string_view, 8> kNames = {"u", "v", "s", "t", "texture_u", "texture_v",
                                                             "texture_s", "texture_t"};
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

bool same_column_value(const Column& a, uint32_t i, const Column& b, uint32_t j, double tolerance) {
  if (!a.is_list) return same_value(a.values[i], b.values[j], tolerance);
  const uint32_t na = a.offsets[i + 1] - a.offsets[i], nb = b.offsets[j + 1] - b.offsets[j];
  if (na != nb) return false;
  for (uint32_t k = 0; k < na; ++k)
    if (!same_value(a.values[a.offsets[i] + k], b.values[b.offsets[j] + k], tolerance)) return false;
  return true;
}

// A per-corner pool entry (texcoord or normal) by value; absent equals only absent.
bool same_pool_value(const std::vector<uint32_t>& ca, const std::vector<double>& pa, size_t dim_a, uint32_t corner_a,
                     const std::vector<uint32_t>& cb, const std::vector<double>& pb, size_t dim_b, uint32_t corner_b,
                     double tolerance) {
  const uint32_t ia = ca.empty() ? kNone : ca[corner_a], ib = cb.empty() ? kNone : cb[corner_b];
  if (ia == kNone || ib == kNone) return ia == ib;
  if (dim_a != dim_b) return false;
  for (size_t k = 0; k < dim_a; ++k)
    if (!same_value(pa[ia * dim_a + k], pb[ib * dim_b + k], tolerance)) return false;
  return true;
}

std::string_view name_of(const Mesh& m, const std::vector<uint32_t>& ids, uint32_t f) {
  if (ids.empty() || ids[f] == kNone) return {};
  return m.names[ids[f]];
}

uint32_t smoothing_of(const Mesh& m, uint32_t f) {
  const uint32_t s = m.face_smoothing.empty() ? kNone : m.face_smoothing[f];
  return s == kNone ? 0 : s;
}

}  // namespace

bool same_value(double a, double b) { return a == b || std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

// NaN and infinities fail the difference test, so they are the same only by value.
bool same_value(double a, double b, double tolerance) { return same_value(a, b) || std::fabs(a - b) <= tolerance; }

std::vector<ElementChange::ColumnPair> ElementChange::pair_columns(const std::vector<Column>& a,
                                                                   const std::vector<Column>& b,
                                                                   AttributeTolerance tolerance) {
  std::vector<ColumnPair> out;
  for (const Column& ca : a)
    for (const Column& cb : b)
      if (ca.name == cb.name && ca.is_list == cb.is_list) {
        double tol = is_normal(ca.name) ? tolerance.normal : is_texcoord(ca.name) ? tolerance.texcoord : 0.0;
        out.push_back({&ca, &cb, is_colour(ca.name), tol});
        break;
      }
  return out;
}

ElementChange::ElementChange(const Mesh& a, const Mesh& b, AttributeTolerance tolerance)
    : a_(a), b_(b), tolerance_(tolerance),
      vertex_columns_(pair_columns(a.vertex_columns, b.vertex_columns, tolerance)),
      face_columns_(pair_columns(a.face_columns, b.face_columns, {})) {}

VertexChange ElementChange::vertex(uint32_t va, uint32_t vb) const {
  VertexChange c;
  for (int k = 0; k < 3; ++k)
    c.position = c.position || !same_value(a_.positions[3 * size_t(va) + k], b_.positions[3 * size_t(vb) + k]);
  for (const ColumnPair& p : vertex_columns_)
    if (!same_column_value(*p.a, va, *p.b, vb, p.tolerance)) (p.colour ? c.colour : c.columns) = true;
  return c;
}

FaceChange ElementChange::face(uint32_t fa, uint32_t fb, uint32_t rotation) const {
  FaceChange c;
  const uint32_t n = a_.face_size(fa), oa = a_.face_offsets[fa], ob = b_.face_offsets[fb];
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t ka = oa + k, kb = ob + (k + rotation) % n;
    c.texcoords = c.texcoords || !same_pool_value(a_.corner_texcoords, a_.texcoords, a_.texcoord_dim, ka,
                                                  b_.corner_texcoords, b_.texcoords, b_.texcoord_dim, kb,
                                                  tolerance_.texcoord);
    c.normals = c.normals || !same_pool_value(a_.corner_normals, a_.normals, 3, ka, b_.corner_normals, b_.normals,
                                              3, kb, tolerance_.normal);
  }
  for (const ColumnPair& p : face_columns_)
    if (!same_column_value(*p.a, fa, *p.b, fb, p.tolerance)) (p.colour ? c.colour : c.columns) = true;
  c.object = name_of(a_, a_.face_objects, fa) != name_of(b_, b_.face_objects, fb);
  c.group = name_of(a_, a_.face_groups, fa) != name_of(b_, b_.face_groups, fb);
  c.material = name_of(a_, a_.face_materials, fa) != name_of(b_, b_.face_materials, fb);
  c.smoothing = smoothing_of(a_, fa) != smoothing_of(b_, fb);
  return c;
}

}  // namespace mvcs::core::matching
