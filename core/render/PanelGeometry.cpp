#include "core/render/PanelGeometry.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace mvcs::core::render {

namespace {

// Brightness of a face lit by one directional light from either side, over an ambient
// floor high enough that faces edge-on to the light still show their colour.
constexpr double kAmbient = 0.32, kDiffuse = 0.68;
// Float range with room for the view rotation and the centring: |x| <= 1e30 stays finite.
constexpr double kFar = 1e30;

bool face_drawable(const Mesh& m, size_t f, const std::vector<std::uint8_t>& finite) {
  uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
  if (e - b < 3) return false;
  for (uint32_t c = b; c < e; ++c)
    if (!finite[m.corner_vertices[c]]) return false;
  return true;
}

// shade256: brightness in 1/256ths, at most 256.
std::uint8_t lit(std::uint8_t channel, unsigned shade256) { return std::uint8_t((channel * shade256 + 128) >> 8); }

}  // namespace

PanelGeometry build_faces(const Panel& panel, const ViewBasis& basis, const std::array<double, 3>& light) {
  PanelGeometry g;
  if (!panel.mesh) return g;
  const Mesh& m = *panel.mesh;
  size_t nv = m.vertex_count(), nf = m.face_count();
  if (!panel.face_colors.empty() && panel.face_colors.size() != nf)
    throw RenderError("panel '" + panel.caption + "': " + std::to_string(panel.face_colors.size()) +
                      " face colours for " + std::to_string(nf) + " faces");
  if (!panel.vertex_colors.empty() && panel.vertex_colors.size() != nv)
    throw RenderError("panel '" + panel.caption + "': " + std::to_string(panel.vertex_colors.size()) +
                      " vertex colours for " + std::to_string(nv) + " vertices");

  const double* p = m.positions.data();
  // Drawing is in floats: a coordinate beyond kFar (NaN and Inf included) could not be
  // placed, and is skipped with its faces.
  g.vertex_finite.assign(nv, 0);
  for (size_t v = 0; v < nv; ++v)
    g.vertex_finite[v] = std::abs(p[3 * v]) <= kFar && std::abs(p[3 * v + 1]) <= kFar && std::abs(p[3 * v + 2]) <= kFar;

  // Bounds in mesh coordinates of the corners of drawable faces, for the reference point.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t f = 0; f < nf; ++f) {
    if (!face_drawable(m, f, g.vertex_finite)) continue;
    for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[3 * size_t(m.corner_vertices[c]) + k]);
        hi[k] = std::max(hi[k], p[3 * size_t(m.corner_vertices[c]) + k]);
      }
  }
  if (!(lo[0] <= hi[0])) return g;  // nothing drawable
  double centre[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};

  g.vertex_xyz.assign(3 * nv, 0.0f);
  for (size_t v = 0; v < nv; ++v) {
    if (!g.vertex_finite[v]) continue;
    double d[3] = {p[3 * v] - centre[0], p[3 * v + 1] - centre[1], p[3 * v + 2] - centre[2]};
    g.vertex_xyz[3 * v] = float(dot(basis.right, d));
    g.vertex_xyz[3 * v + 1] = float(dot(basis.up, d));
    g.vertex_xyz[3 * v + 2] = float(dot(basis.back, d));
  }

  size_t triangles = 0;
  std::vector<std::uint8_t> used(nv, 0);
  for (size_t f = 0; f < nf; ++f) {
    if (!face_drawable(m, f, g.vertex_finite)) continue;
    ++g.drawn_faces;
    triangles += m.face_size(f) - 2;
    for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) used[m.corner_vertices[c]] = 1;
  }
  if (g.drawn_faces == 0) return g;
  g.box.empty = false;
  for (int k = 0; k < 3; ++k) {
    g.box.min[k] = INFINITY;
    g.box.max[k] = -INFINITY;
  }
  for (size_t v = 0; v < nv; ++v)
    if (used[v])
      for (int k = 0; k < 3; ++k) {
        g.box.min[k] = std::min<double>(g.box.min[k], g.vertex_xyz[3 * v + k]);
        g.box.max[k] = std::max<double>(g.box.max[k], g.vertex_xyz[3 * v + k]);
      }

  g.triangle_xyz.resize(triangles * 9);
  g.triangle_rgba.resize(triangles * 12);
  float* out_xyz = g.triangle_xyz.data();
  std::uint8_t* out_rgba = g.triangle_rgba.data();
  const std::uint32_t* cv = m.corner_vertices.data();
  // A sample of polygon sides for the typical on-screen edge length.
  std::vector<float> sides;
  size_t side_stride = std::max<size_t>(1, g.drawn_faces / 4096);
  size_t drawn = 0;
  for (size_t f = 0; f < nf; ++f) {
    if (!face_drawable(m, f, g.vertex_finite)) continue;
    uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
    // Newell's normal: well defined for non-planar and concave polygons alike.
    double n[3] = {0, 0, 0};
    for (uint32_t c = b; c < e; ++c) {
      const double* a = p + 3 * size_t(cv[c]);
      const double* q = p + 3 * size_t(cv[c + 1 == e ? b : c + 1]);
      n[0] += (a[1] - q[1]) * (a[2] + q[2]);
      n[1] += (a[2] - q[2]) * (a[0] + q[0]);
      n[2] += (a[0] - q[0]) * (a[1] + q[1]);
    }
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double cosine = len > 0 ? std::abs(n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / len : 0.0;
    if (!std::isfinite(cosine)) cosine = 0;
    unsigned shade = unsigned(std::lround(std::min(1.0, kAmbient + kDiffuse * cosine) * 256));

    bool face_colour = !panel.face_colors.empty() && panel.face_colors[f].a != 0;
    bool vertex_colour = !face_colour && !panel.vertex_colors.empty();
    Rgba flat = face_colour ? panel.face_colors[f] : kNeutralGray;
    auto emit = [&](uint32_t v) {
      const float* s = &g.vertex_xyz[3 * size_t(v)];
      out_xyz[0] = s[0];
      out_xyz[1] = s[1];
      out_xyz[2] = s[2];
      out_xyz += 3;
      Rgba c = vertex_colour ? panel.vertex_colors[v] : flat;
      out_rgba[0] = lit(c.r, shade);
      out_rgba[1] = lit(c.g, shade);
      out_rgba[2] = lit(c.b, shade);
      out_rgba[3] = 255;
      out_rgba += 4;
    };
    for (uint32_t c = b + 1; c + 1 < e; ++c) {
      emit(cv[b]);
      emit(cv[c]);
      emit(cv[c + 1]);
    }
    if (drawn++ % side_stride == 0)
      for (uint32_t c = b; c < e; ++c) {
        const float* a = &g.vertex_xyz[3 * size_t(cv[c])];
        const float* q = &g.vertex_xyz[3 * size_t(cv[c + 1 == e ? b : c + 1])];
        float dx = a[0] - q[0], dy = a[1] - q[1];
        sides.push_back(std::sqrt(dx * dx + dy * dy));
      }
  }
  if (!sides.empty()) {
    auto mid = sides.begin() + std::ptrdiff_t(sides.size() / 2);
    std::nth_element(sides.begin(), mid, sides.end());
    g.typical_edge = *mid;
  }
  return g;
}

std::vector<float> build_edges(const Mesh& m, const PanelGeometry& g) {
  std::vector<std::uint64_t> keys;
  keys.reserve(m.corner_count());
  const std::uint32_t* cv = m.corner_vertices.data();
  for (size_t f = 0; f < m.face_count(); ++f) {
    if (!face_drawable(m, f, g.vertex_finite)) continue;
    uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
    for (uint32_t c = b; c < e; ++c) {
      std::uint64_t u = cv[c], v = cv[c + 1 == e ? b : c + 1];
      if (u == v) continue;
      // Each side once, whichever faces share it and however they are oriented.
      keys.push_back(std::min(u, v) << 32 | std::max(u, v));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<float> lines(keys.size() * 6);
  float* out = lines.data();
  for (std::uint64_t k : keys) {
    const float* a = &g.vertex_xyz[3 * size_t(k >> 32)];
    const float* q = &g.vertex_xyz[3 * size_t(k & 0xFFFFFFFFu)];
    out[0] = a[0], out[1] = a[1], out[2] = a[2], out[3] = q[0], out[4] = q[1], out[5] = q[2];
    out += 6;
  }
  return lines;
}

}  // namespace mvcs::core::render
