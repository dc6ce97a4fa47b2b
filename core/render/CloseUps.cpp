#include "core/render/CloseUps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/UnionFind.h"
#include "core/geometry/Box.h"
#include "core/geometry/MeshBuilder.h"
#include "core/geometry/Polygon.h"
#include "core/render/ViewBasis.h"

namespace mvcs::core::render {
namespace {

using geometry::Box;
using geometry::cross;
using geometry::dot;
using geometry::norm;
using geometry::position;
using geometry::sub;
using geometry::Vec3;

// Coordinates the renderer draws (it skips the rest).
bool drawable(const Mesh& m, uint32_t v) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(m.positions[3 * size_t(v) + k]) <= 1e30)) return false;
  return true;
}

struct ChangedFace {
  size_t panel;
  uint32_t face;
  Vec3 centroid;
  Vec3 normal;  // Newell normal, length twice the area
  uint8_t focus = kFocusFirstSide;
  Box corners;  // of its corners: a spot is as large as its faces, not their centroids
};

uint8_t focus_of(const Panel& p, uint32_t f) {
  if (!p.close_up_focus.empty()) return p.close_up_focus[f];
  if (!p.face_colors.empty() && p.face_colors[f].a != 0)
    return p.face_colors[f] == kNeutralGray ? kFocusNone : kFocusFirstSide;
  if (p.vertex_colors.empty()) return kFocusNone;
  const Mesh& m = *p.mesh;
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
    if (!(p.vertex_colors[m.corner_vertices[k]] == kNeutralGray)) return kFocusFirstSide;
  return kFocusNone;
}

// A drawn face's centroid and Newell normal; false for faces the renderer skips.
bool face_geometry(const Mesh& m, uint32_t f, Vec3& centroid, Vec3& normal) {
  const uint32_t b = m.face_offsets[f], n = m.face_size(f);
  if (n < 3) return false;
  for (uint32_t k = 0; k < n; ++k)
    if (!drawable(m, m.corner_vertices[b + k])) return false;
  centroid = geometry::centroid(m, f);
  normal = geometry::newell_normal(m, f);
  return true;
}

struct Spot {
  Box box;
  size_t faces = 0;
  Vec3 outward{0, 0, 0};     // sum of the faces' normals (orientation still unknown)
  double normal_length = 0;  // sum of their lengths
  double radius = 0;         // of the ball a close-up shows
  bool hidden = false;       // most of it is behind other faces from the camera
  std::optional<Vec3> facing;  // the way the spot faces, when it is one patch
  std::vector<uint32_t> members;  // its changed faces (indices into the list of them)
  uint8_t focus = kFocusMinor;    // the first in close-up order among its faces' (kFocus*)
};

// A coarse depth map of each panel as the camera sees it: per cell of a grid over the
// view plane, the nearest vertex's or face centroid's depth. A changed face is seen
// when nothing in its cell is nearer by more than two cells.
class Visibility {
 public:
  Visibility(const std::vector<Panel>& panels, const ViewBasis& basis, double diag) : basis_(basis) {
    // Cells a few faces wide, so that the splatted points of a surface leave no gaps.
    std::vector<double> sizes;
    for (const Panel& p : panels)
      for (uint32_t f = 0; f < p.mesh->face_count(); f += 1 + uint32_t(p.mesh->face_count() / 2000)) {
        Vec3 c, n;
        if (face_geometry(*p.mesh, f, c, n)) sizes.push_back(std::sqrt(norm(n) / 2));
      }
    double typical = 0;
    if (!sizes.empty()) {
      std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
      typical = sizes[sizes.size() / 2];
    }
    cell_ = std::max(diag / kCells, 2 * typical);
    if (!(cell_ > 0)) cell_ = 1;
    for (const Panel& p : panels) {
      std::unordered_map<uint64_t, double> nearest;
      const Mesh& m = *p.mesh;
      auto splat = [&](const Vec3& q) {
        auto [it, fresh] = nearest.try_emplace(key(q), depth(q));
        if (!fresh) it->second = std::max(it->second, depth(q));
      };
      for (uint32_t f = 0; f < m.face_count(); ++f) {
        Vec3 c, n;
        if (face_geometry(m, f, c, n)) splat(c);
      }
      for (uint32_t v = 0; v < m.vertex_count(); ++v)
        if (drawable(m, v)) splat(position(m, v));
      maps_.push_back(std::move(nearest));
    }
  }
  bool seen(size_t panel, const Vec3& centroid) const {
    auto it = maps_[panel].find(key(centroid));
    return it == maps_[panel].end() || depth(centroid) >= it->second - 2 * cell_;
  }

 private:
  static constexpr double kCells = 160;
  double depth(const Vec3& p) const { return dot(basis_.back, p); }
  uint64_t key(const Vec3& p) const {
    int64_t x = int64_t(std::floor(dot(basis_.right, p) / cell_)), y = int64_t(std::floor(dot(basis_.up, p) / cell_));
    return (uint64_t(x & 0xFFFFFFFF) << 32) | uint64_t(y & 0xFFFFFFFF);
  }
  ViewBasis basis_;
  double cell_ = 1;
  std::vector<std::unordered_map<uint64_t, double>> maps_;
};

constexpr size_t kSpotsLooked = 16;  // the largest spots, the ones worth a close-up

// The way a spot faces: its faces' summed normal, turned to the side of the spot's plane
// with less of the surrounding surface (a patch has the body behind it), whatever the
// faces' orientation. None for a spot that is not roughly one patch facing one way (a
// ring around a limb).
std::optional<Vec3> facing(const Spot& spot, const std::vector<Panel>& panels) {
  double n = norm(spot.outward);
  if (!(n > 0.3 * spot.normal_length)) return std::nullopt;
  Vec3 dir{spot.outward[0] / n, spot.outward[1] / n, spot.outward[2] / n};
  Vec3 centre = spot.box.centre();
  long balance = 0;
  for (const Panel& p : panels)
    for (uint32_t v = 0; v < p.mesh->vertex_count(); ++v) {
      if (!drawable(*p.mesh, v)) continue;
      Vec3 d = sub(position(*p.mesh, v), centre);
      if (norm(d) <= spot.radius) balance += dot(d, dir) > 0 ? 1 : -1;
    }
  if (balance > 0)
    for (double& x : dir) x = -x;
  return dir;
}

// Changed faces clustered on a grid of `cell`-sized cells, neighbouring cells joined.
std::vector<Spot> find_spots(const std::vector<ChangedFace>& faces, double cell, const Vec3& centre) {
  // Cells are counted from the centre so that keys stay small.
  auto key_of = [](int64_t x, int64_t y, int64_t z) {
    return (uint64_t(x & 0x1FFFFF) << 42) | (uint64_t(y & 0x1FFFFF) << 21) | uint64_t(z & 0x1FFFFF);
  };
  std::unordered_map<uint64_t, uint32_t> cell_id;
  std::vector<std::array<int64_t, 3>> cells;
  std::vector<uint32_t> face_cell(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    std::array<int64_t, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = int64_t(std::floor((faces[i].centroid[k] - centre[k]) / cell));
    auto [it, fresh] = cell_id.try_emplace(key_of(c[0], c[1], c[2]), uint32_t(cells.size()));
    if (fresh) cells.push_back(c);
    face_cell[i] = it->second;
  }
  UnionFind joined(cells.size());
  for (uint32_t i = 0; i < cells.size(); ++i)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cell_id.find(key_of(cells[i][0] + dx, cells[i][1] + dy, cells[i][2] + dz));
          if (it == cell_id.end()) continue;
          joined.unite(i, it->second);
        }
  std::vector<int32_t> spot_of(cells.size(), -1);
  std::vector<Spot> spots;
  for (size_t i = 0; i < faces.size(); ++i) {
    uint32_t r = joined.find(face_cell[i]);
    if (spot_of[r] < 0) {
      spot_of[r] = int32_t(spots.size());
      spots.emplace_back();
    }
    Spot& s = spots[spot_of[r]];
    s.box.add(faces[i].corners);
    ++s.faces;
    s.members.push_back(uint32_t(i));
    s.focus = std::min(s.focus, faces[i].focus);
    for (int k = 0; k < 3; ++k) s.outward[k] += faces[i].normal[k];
    s.normal_length += norm(faces[i].normal);
  }
  return spots;
}

// Rodrigues: the rotation taking unit `from` onto unit `to`, as a 3x3 row-major matrix.
std::array<double, 9> rotation(const Vec3& from, const Vec3& to, const Vec3& fallback_axis) {
  Vec3 axis = cross(from, to);
  double s = norm(axis), c = dot(from, to);
  if (s < 1e-9) {
    if (c > 0) return {1, 0, 0, 0, 1, 0, 0, 0, 1};
    axis = fallback_axis, s = 0, c = -1;  // half a turn
  } else {
    for (double& x : axis) x /= s;
  }
  const double x = axis[0], y = axis[1], z = axis[2], t = 1 - c;
  return {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,  //
          t * x * y + s * z, t * y * y + c,     t * y * z - s * x,  //
          t * x * z - s * y, t * y * z + s * x, t * z * z + c};
}

// The colours of the vertices `kept` (q's, by p's indices) that have a size, relative to
// the largest size among them (Panel::vertex_amounts).
void redraw_amounts(const Panel& p, const std::vector<uint32_t>& kept, Panel& q) {
  double largest = 0;
  for (uint32_t v : kept)
    if (std::isfinite(p.vertex_amounts[v])) largest = std::max(largest, p.vertex_amounts[v]);
  if (q.vertex_colors.empty()) q.vertex_colors.assign(kept.size(), kNeutralGray);
  for (size_t i = 0; i < kept.size(); ++i) {
    const double a = p.vertex_amounts[kept[i]];
    if (!(a > 0)) continue;
    q.vertex_colors[i] = move_color(p.amount_color, std::isfinite(a) && largest > 0 ? a / largest : 1.0);
  }
}

// Panel `p` cut to the faces whose centroid is within `radius` of `centre`, turned by `r`
// about `centre`; its mesh goes to `out`.
Panel cut(const Panel& p, const Vec3& centre, double radius, const std::array<double, 9>& r, Mesh& out) {
  const Mesh& m = *p.mesh;
  Panel q;
  q.caption = p.caption;
  q.shaded = p.shaded;
  q.outline_color = p.outline_color;
  const Mesh nothing;
  geometry::MeshBuilder cut(nothing);  // positions and faces only: that is what is drawn
  std::vector<uint32_t> id(m.vertex_count(), kNone), corners, kept;
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    Vec3 c, n;
    if (!face_geometry(m, f, c, n) || norm(sub(c, centre)) > radius) continue;
    corners.clear();
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      uint32_t v = m.corner_vertices[k];
      if (id[v] == kNone) {
        Vec3 d = sub(position(m, v), centre), turned;
        for (int i = 0; i < 3; ++i) turned[i] = centre[i] + r[3 * i] * d[0] + r[3 * i + 1] * d[1] + r[3 * i + 2] * d[2];
        id[v] = cut.add_vertex(turned);
        kept.push_back(v);
        if (!p.vertex_colors.empty()) q.vertex_colors.push_back(p.vertex_colors[v]);
      }
      corners.push_back(id[v]);
    }
    cut.add_face(corners);
    if (!p.face_colors.empty()) q.face_colors.push_back(p.face_colors[f]);
    if (!p.outline_faces.empty()) q.outline_faces.push_back(p.outline_faces[f]);
  }
  out = cut.finish();
  q.mesh = &out;
  for (uint32_t v : p.marked_vertices)
    if (v < id.size() && id[v] != kNone) q.marked_vertices.push_back(id[v]);
  for (const auto& [v, n] : p.hedgehogs) {
    if (v >= id.size() || id[v] == kNone) continue;
    Vec3 turned;
    for (int i = 0; i < 3; ++i) turned[i] = r[3 * i] * n[0] + r[3 * i + 1] * n[1] + r[3 * i + 2] * n[2];
    q.hedgehogs.push_back({id[v], turned});
  }
  if (!p.vertex_amounts.empty()) redraw_amounts(p, kept, q);
  return q;
}

// Up to kMaxCloseUps of `spots` (largest first) in close-up order: conflicts, then each
// side's largest in turn, then minor changes; a spot inside the ball of one chosen
// before is seen there already.
std::vector<Spot> choose(std::vector<Spot> spots) {
  std::vector<Spot> chosen;
  std::vector<uint8_t> taken(spots.size(), 0);
  auto take = [&](size_t i) {
    taken[i] = 1;
    for (const Spot& c : chosen)
      if (norm(sub(spots[i].box.centre(), c.box.centre())) < c.radius) return;
    if (chosen.size() < size_t(kMaxCloseUps)) chosen.push_back(spots[i]);
  };
  for (size_t i = 0; i < spots.size(); ++i)
    if (spots[i].focus == kFocusConflict) take(i);
  for (bool more = true; more;) {  // one of each side per round
    more = false;
    for (uint8_t side : {kFocusFirstSide, kFocusSecondSide})
      for (size_t i = 0; i < spots.size(); ++i)
        if (!taken[i] && spots[i].focus == side) {
          take(i);
          more = true;
          break;
        }
  }
  for (size_t i = 0; i < spots.size(); ++i)
    if (!taken[i]) take(i);
  return chosen;
}

}  // namespace

Image render_with_close_ups(const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend,
                            const RenderOptions& options) {
  if (options.width < 320 || options.height < 300) return render(panels, legend, options);
  for (const Panel& p : panels)  // render() names the mismatch; close-ups must not index past it
    if (!p.mesh || (!p.face_colors.empty() && p.face_colors.size() != p.mesh->face_count()) ||
        (!p.vertex_colors.empty() && p.vertex_colors.size() != p.mesh->vertex_count()) ||
        (!p.vertex_amounts.empty() && p.vertex_amounts.size() != p.mesh->vertex_count()) ||
        (!p.close_up_focus.empty() && p.close_up_focus.size() != p.mesh->face_count()) ||
        (!p.outline_faces.empty() && p.outline_faces.size() != p.mesh->face_count()))
      return render(panels, legend, options);

  Box whole;
  std::vector<ChangedFace> faces;
  for (size_t i = 0; i < panels.size(); ++i) {
    const Mesh& m = *panels[i].mesh;
    for (uint32_t v = 0; v < m.vertex_count(); ++v)
      if (drawable(m, v)) whole.add(position(m, v));
    for (uint32_t f = 0; f < m.face_count(); ++f) {
      ChangedFace c{i, f, {}, {}, focus_of(panels[i], f), {}};
      if (c.focus == kFocusNone || !face_geometry(m, f, c.centroid, c.normal)) continue;
      for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) c.corners.add(position(m, m.corner_vertices[k]));
      faces.push_back(c);
    }
  }
  const double diag = whole.diagonal();
  std::vector<Spot> spots;
  if (diag > 0 && !faces.empty()) spots = find_spots(faces, 0.04 * diag, whole.centre());
  std::stable_sort(spots.begin(), spots.end(), [](const Spot& a, const Spot& b) { return a.faces > b.faces; });
  if (spots.size() > kSpotsLooked) spots.resize(kSpotsLooked);
  const ViewBasis basis = view_basis(options.view);
  const Vec3 back = basis.back;
  const Visibility visibility(panels, basis, diag);
  for (Spot& s : spots) {
    // Room around the spot to see where it is, at least a few percent of the whole.
    s.radius = std::max(1.5 * s.box.diagonal(), 0.05 * diag);
    s.facing = facing(s, panels);
    size_t seen = 0;
    for (uint32_t i : s.members) seen += visibility.seen(faces[i].panel, faces[i].centroid);
    s.hidden = seen < s.members.size() / 2;
  }
  // A large hidden spot's ball would hold most of the mesh again: only a smaller second view.
  std::erase_if(spots, [&](const Spot& s) {
    const double d = s.box.diagonal();
    return d >= kCloseUpSpot * diag && (!s.hidden || d >= kHiddenSpotMax * diag);
  });
  spots = choose(std::move(spots));
  if (spots.empty()) return render(panels, legend, options);

  const int rows = int(spots.size());
  // The main row keeps room for its title and legend.
  const int close_h = int(options.height * (rows == 1 ? 0.38 : 0.26));
  RenderOptions main_o = options, close_o = options;
  // Labels as large in every row as in a picture of the full size.
  main_o.text_scale = close_o.text_scale =
      options.text_scale > 0 ? options.text_scale : std::min(options.width, options.height) < 320 ? 1 : 2;
  main_o.height = options.height - rows * close_h;
  close_o.height = close_h;
  Image out;
  out.width = options.width;
  out.height = options.height;
  out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 0);
  paste(out, render(panels, legend, main_o), 0);

  for (int s = 0; s < rows; ++s) {
    const Spot& spot = spots[s];
    Vec3 centre = spot.box.centre();
    const double radius = spot.radius;
    std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
    bool turned = false;
    Vec3 up = basis.up;
    if (spot.facing && dot(*spot.facing, back) < 0.5) {
      r = rotation(*spot.facing, back, up);
      turned = true;
    } else if (!spot.facing && spot.hidden) {
      r = rotation(back, {-back[0], -back[1], -back[2]}, up);  // seen from behind
      turned = true;
    }
    std::vector<Mesh> meshes(panels.size());
    std::vector<Panel> cut_panels;
    for (size_t i = 0; i < panels.size(); ++i) cut_panels.push_back(cut(panels[i], centre, radius, r, meshes[i]));
    int y0 = main_o.height + s * close_h;
    close_o.title.clear();
    std::vector<TextBox> boxes;
    close_o.text_boxes = options.text_boxes ? &boxes : nullptr;
    // The row's label is a legend of words: beside the panels or above them, whichever
    // leaves them larger.
    const std::vector<LegendEntry> label{
        {Rgba{0, 0, 0, 0}, "close-up " + std::to_string(s + 1) + (turned ? ", turned to face you" : "")}};
    paste(out, render(cut_panels, label, close_o), y0);
    for (TextBox& b : boxes) {
      b.y0 += y0, b.y1 += y0;
      options.text_boxes->push_back(std::move(b));
    }
    for (int x = 0; x < out.width; ++x) out.set(x, y0, kRuleGray);
  }
  return out;
}

}  // namespace mvcs::core::render
