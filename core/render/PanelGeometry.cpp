#include "core/render/PanelGeometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/geometry/Polygon.h"

namespace mvcs::core::render {

namespace {

// Brightness of a face lit by one directional light from either side, over an ambient
// floor high enough that faces edge-on to the light still show their colour.
constexpr double kAmbient = 0.32, kDiffuse = 0.68;
// An unshaded panel still turns a little with the light, so that its form reads while
// every face keeps nearly its own colour.
constexpr double kFlatAmbient = 0.85;
// Float range with room for the view rotation and the centring: |x| <= 1e30 stays finite.
constexpr double kFar = 1e30;

bool face_drawable(const Mesh& m, size_t f, const std::vector<std::uint8_t>& finite) {
  uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
  if (e - b < 3) return false;
  for (uint32_t c = b; c < e; ++c)
    if (!finite[m.corner_vertices[c]]) return false;
  return true;
}

// Drawing is in floats: a coordinate beyond kFar (NaN and Inf included) could not be
// placed, and is skipped with its faces.
std::vector<std::uint8_t> finite_vertices(const Mesh& m) {
  std::vector<std::uint8_t> finite(m.vertex_count());
  const double* p = m.positions.data();
  for (size_t v = 0; v < finite.size(); ++v)
    finite[v] = std::abs(p[3 * v]) <= kFar && std::abs(p[3 * v + 1]) <= kFar && std::abs(p[3 * v + 2]) <= kFar;
  return finite;
}

// A direction in mesh coordinates along the view's axes.
geometry::Vec3 in_view(const ViewBasis& basis, const geometry::Vec3& d) {
  return {geometry::dot(basis.right, d), geometry::dot(basis.up, d), geometry::dot(basis.back, d)};
}

// Every finite vertex's position relative to `centre` along the view's axes (0 for the
// others; their faces are not drawn).
std::vector<float> view_coordinates(const Mesh& m, const std::vector<std::uint8_t>& finite, const ViewBasis& basis,
                                    const geometry::Vec3& centre) {
  std::vector<float> xyz(3 * m.vertex_count(), 0.0f);
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    if (!finite[v]) continue;
    const geometry::Vec3 d = in_view(basis, geometry::sub(geometry::position(m, uint32_t(v)), centre));
    for (int k = 0; k < 3; ++k) xyz[3 * v + k] = float(d[k]);
  }
  return xyz;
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
  if (!panel.outline_faces.empty() && panel.outline_faces.size() != nf)
    throw RenderError("panel '" + panel.caption + "': " + std::to_string(panel.outline_faces.size()) +
                      " outline marks for " + std::to_string(nf) + " faces");
  if (!panel.vertex_colors.empty() && panel.vertex_colors.size() != nv)
    throw RenderError("panel '" + panel.caption + "': " + std::to_string(panel.vertex_colors.size()) +
                      " vertex colours for " + std::to_string(nv) + " vertices");

  g.vertex_finite = finite_vertices(m);

  // Bounds in mesh coordinates of the corners of drawable faces, for the reference point.
  geometry::Box bounds;
  for (size_t f = 0; f < nf; ++f) {
    if (!face_drawable(m, f, g.vertex_finite)) continue;
    for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) bounds.add(geometry::position(m, m.corner_vertices[c]));
  }
  if (bounds.empty()) return g;  // nothing drawable
  const geometry::Vec3 centre = panel.frame.empty() ? bounds.centre() : panel.frame.centre();

  g.vertex_xyz = view_coordinates(m, g.vertex_finite, basis, centre);
  if (panel.ghost) {
    PanelGeometry ghost;
    ghost.vertex_finite = finite_vertices(*panel.ghost);
    ghost.vertex_xyz = view_coordinates(*panel.ghost, ghost.vertex_finite, basis, centre);
    g.ghost_lines = build_edges(*panel.ghost, ghost);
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
  for (size_t v = 0; v < nv; ++v)
    if (used[v]) g.box.add(geometry::Vec3{g.vertex_xyz[3 * v], g.vertex_xyz[3 * v + 1], g.vertex_xyz[3 * v + 2]});
  if (!panel.frame.empty()) {
    g.box = geometry::Box{};
    for (int i = 0; i < 8; ++i) {
      const geometry::Vec3 corner{i & 1 ? panel.frame.hi[0] : panel.frame.lo[0], i & 2 ? panel.frame.hi[1] : panel.frame.lo[1],
                                  i & 4 ? panel.frame.hi[2] : panel.frame.lo[2]};
      g.box.add(in_view(basis, geometry::sub(corner, centre)));
    }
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
    const geometry::Vec3 n = geometry::newell_normal(m, uint32_t(f));
    double len = geometry::norm(n);
    double cosine = len > 0 ? std::abs(geometry::dot(n, light)) / len : 0.0;
    if (!std::isfinite(cosine)) cosine = 0;
    const double brightness = panel.shaded ? kAmbient + kDiffuse * cosine : kFlatAmbient + (1 - kFlatAmbient) * cosine;
    unsigned shade = unsigned(std::lround(std::min(1.0, brightness) * 256));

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
    geometry::for_each_fan_triangle(e - b, [&](uint32_t i, uint32_t j, uint32_t k) {
      emit(cv[b + i]);
      emit(cv[b + j]);
      emit(cv[b + k]);
    });
    if (drawn++ % side_stride == 0)
      for (uint32_t c = b; c < e; ++c) {
        const float* a = &g.vertex_xyz[3 * size_t(cv[c])];
        const float* q = &g.vertex_xyz[3 * size_t(cv[c + 1 == e ? b : c + 1])];
        float dx = a[0] - q[0], dy = a[1] - q[1];
        sides.push_back(std::sqrt(dx * dx + dy * dy));
      }
  }
  if (!panel.outline_faces.empty()) g.outline_lines = build_edges(m, g, &panel.outline_faces);
  // Crosses a twenty-fifth of the panel wide, in the view plane.
  const float arm = float(0.02 * std::max(g.box.extent()[0], g.box.extent()[1]));
  for (uint32_t v : panel.marked_vertices) {
    if (v >= nv || !g.vertex_finite[v]) continue;
    const float* c = &g.vertex_xyz[3 * size_t(v)];
    const float cross[12] = {c[0] - arm, c[1], c[2], c[0] + arm, c[1], c[2], c[0], c[1] - arm, c[2], c[0], c[1] + arm, c[2]};
    g.marker_lines.insert(g.marker_lines.end(), std::begin(cross), std::end(cross));
  }
  for (const auto& [v, n] : panel.hedgehogs) {
    if (v >= nv || !g.vertex_finite[v]) continue;
    const geometry::Vec3 d = in_view(basis, n);
    const double len = geometry::norm(d);
    if (!(len > 0) || !std::isfinite(len)) continue;
    const float* c = &g.vertex_xyz[3 * size_t(v)];
    const float k = float(arm / len);
    const float line[6] = {c[0], c[1], c[2], c[0] + k * float(d[0]), c[1] + k * float(d[1]), c[2] + k * float(d[2])};
    g.marker_lines.insert(g.marker_lines.end(), std::begin(line), std::end(line));
    // The camera frames the lines too, so that none reaches into a label.
    if (panel.frame.empty()) g.box.add(geometry::Vec3{line[3], line[4], line[5]});
  }
  if (!sides.empty()) {
    auto mid = sides.begin() + std::ptrdiff_t(sides.size() / 2);
    std::nth_element(sides.begin(), mid, sides.end());
    g.typical_edge = *mid;
  }
  return g;
}

std::vector<float> build_edges(const Mesh& m, const PanelGeometry& g, const std::vector<std::uint8_t>* region) {
  std::vector<std::uint64_t> keys;
  keys.reserve(m.corner_count());
  const std::uint32_t* cv = m.corner_vertices.data();
  for (size_t f = 0; f < m.face_count(); ++f) {
    if (!face_drawable(m, f, g.vertex_finite) || (region && !(*region)[f])) continue;
    uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
    for (uint32_t c = b; c < e; ++c) {
      std::uint64_t u = cv[c], v = cv[c + 1 == e ? b : c + 1];
      if (u == v) continue;
      // Each side once, whichever faces share it and however they are oriented.
      keys.push_back(std::min(u, v) << 32 | std::max(u, v));
    }
  }
  std::sort(keys.begin(), keys.end());
  if (region) {
    // A side the region's faces share twice is inside it; once, on its boundary.
    std::vector<std::uint64_t> boundary;
    for (size_t i = 0; i < keys.size();) {
      size_t j = i;
      while (j < keys.size() && keys[j] == keys[i]) ++j;
      if (j - i == 1) boundary.push_back(keys[i]);
      i = j;
    }
    keys.swap(boundary);
  }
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
