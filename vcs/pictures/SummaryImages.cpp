#include "vcs/pictures/SummaryImages.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_set>

#include "core/Mesh.h"
#include "core/depgraph/TriangleDistance.h"
#include "core/geometry/Polygon.h"
#include "core/render/Image.h"
#include "core/render/Renderer.h"

namespace mvcs::commands {

namespace fs = std::filesystem;
namespace dg = core::depgraph;
namespace rd = core::render;

namespace {

constexpr rd::Rgba kAdded{70, 185, 80, 255};
constexpr rd::Rgba kStrong{235, 175, 30, 255};

rd::Rgba mix(rd::Rgba a, rd::Rgba b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto m = [&](uint8_t x, uint8_t y) { return uint8_t(std::lround(x + (y - x) * t)); };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), 255};
}

// Deleted faces' triangles with a k-d tree over their centroids, for the distance from a
// point to the surface they made.
struct DeletedSurface {
  std::vector<dg::Triangle> tris;
  std::vector<dg::Point> centroid;
  double max_radius = 0;
  size_t kdtree_get_point_count() const { return centroid.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return centroid[i][d]; }
  template <class B> bool kdtree_get_bbox(B&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, DeletedSurface>, DeletedSurface, 3, uint32_t>;

double distance_to(const DeletedSurface& surf, const Tree& tree, const dg::Point& p) {
  // Nearest centroids first; any triangle closer than the best found so far has its
  // centroid within best + max_radius.
  const size_t k = std::min<size_t>(8, surf.centroid.size());
  std::vector<uint32_t> idx(k);
  std::vector<double> d2(k);
  tree.knnSearch(p.data(), k, idx.data(), d2.data());
  double best = INFINITY;
  for (size_t i = 0; i < k; ++i) best = std::min(best, std::sqrt(dg::point_triangle_distance2(p, surf.tris[idx[i]])));
  double r = best + surf.max_radius;
  std::vector<std::pair<uint32_t, double>> hits;
  tree.radiusSearch(p.data(), r * r, hits, nanoflann::SearchParams(32, 0, false));
  for (const auto& [i, dd] : hits) best = std::min(best, std::sqrt(dg::point_triangle_distance2(p, surf.tris[i])));
  return best;
}

}  // namespace

std::vector<fs::path> write_summary_images(const vcs::PathSummary& s, const std::vector<std::vector<uint32_t>>& steps,
                                           const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<fs::path> written;
  std::vector<rd::Image> sheet;
  std::unordered_set<uint32_t> live;  // instances present after the steps so far
  rd::RenderOptions ro;
  ro.width = 800;
  ro.height = 600;
  for (size_t k = 0; k < steps.size(); ++k) {
    auto st = s.stats(steps[k]);
    for (uint32_t f : st.deleted) live.erase(f);
    for (uint32_t f : st.added) live.insert(f);
    std::unordered_set<uint32_t> added(st.added.begin(), st.added.end());

    // The mesh after the step: faces in instance order, corners merged by position.
    std::vector<uint32_t> order(live.begin(), live.end());
    std::sort(order.begin(), order.end());
    core::Mesh m;
    std::map<std::array<double, 3>, uint32_t> vindex;
    std::vector<uint8_t> vertex_added;
    std::vector<rd::Rgba> face_colors;
    for (uint32_t f : order) {
      for (const core::geometry::Vec3& p : s.faces.corners(s.deltas, f)) {
        auto [it, fresh] = vindex.try_emplace(p, uint32_t(m.vertex_count()));
        if (fresh) {
          m.positions.insert(m.positions.end(), p.begin(), p.end());
          vertex_added.push_back(0);
        }
        if (added.count(f)) vertex_added[it->second] = 1;
        m.corner_vertices.push_back(it->second);
      }
      m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
      face_colors.push_back(added.count(f) ? rd::kUseVertexColors : rd::kNeutralGray);
    }
    // Strength: a vertex's distance to the surface the step deleted.
    std::vector<rd::Rgba> vertex_colors(m.vertex_count(), kAdded);
    DeletedSurface surf;
    for (uint32_t f : st.deleted) {
      auto c = s.faces.corners(s.deltas, f);
      core::geometry::for_each_fan_triangle(uint32_t(c.size()), [&](uint32_t i, uint32_t j, uint32_t k) {
        const dg::Triangle t{c[i], c[j], c[k]};
        const dg::Point cen = core::geometry::centroid(t);
        for (const auto& p : t) surf.max_radius = std::max(surf.max_radius, core::geometry::distance(p, cen));
        surf.tris.push_back(t);
        surf.centroid.push_back(cen);
      });
    }
    if (!surf.tris.empty()) {
      Tree tree(3, surf, nanoflann::KDTreeSingleIndexAdaptorParams(16));
      tree.buildIndex();
      std::vector<double> mag(m.vertex_count(), 0);
      double top = 0;
      for (size_t v = 0; v < m.vertex_count(); ++v) {
        if (!vertex_added[v]) continue;
        dg::Point p{m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
        mag[v] = distance_to(surf, tree, p);
        top = std::max(top, mag[v]);
      }
      for (size_t v = 0; v < m.vertex_count(); ++v)
        vertex_colors[v] = vertex_added[v] ? mix(kAdded, kStrong, top > 0 ? mag[v] / top : 0) : rd::kNeutralGray;
    }
    rd::Panel panel{&m, face_colors, vertex_colors, ""};
    char caption[160];
    std::snprintf(caption, sizeof caption, "step %zu/%zu: %zu commits, +%zu -%zu faces", k + 1, steps.size(),
                  steps[k].size(), st.faces_added, st.faces_deleted);
    panel.caption = caption;
    std::vector<rd::LegendEntry> legend{{kAdded, "added"}, {kStrong, "strong change"}};
    rd::Image img = rd::render({panel}, legend, ro);
    char name[32];
    std::snprintf(name, sizeof name, "step_%02zu.png", k + 1);
    rd::write_png(dir / name, img);
    written.push_back(dir / name);
    sheet.push_back(std::move(img));
  }
  if (!sheet.empty()) {
    int columns = int(std::ceil(std::sqrt(double(sheet.size()))));
    rd::write_png(dir / "summary.png", rd::contact_sheet(sheet, columns, 400, 300));
    written.push_back(dir / "summary.png");
  }
  return written;
}

}  // namespace mvcs::commands
