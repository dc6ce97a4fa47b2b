#include "core/merge/MeshMerge.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/UnionFind.h"
#include "core/geometry/MeshBuilder.h"
#include "core/geometry/Vec3.h"
#include "core/matching/ElementChange.h"
#include "core/distance/MeshGraph.h"
#include "core/merge/MergeSteps.h"

namespace mvcs::core::merge {
namespace {

using namespace detail;

using distance::kUnmatched;
using matching::ElementChange;
using matching::Matching;

using geometry::Vec3;
using geometry::position;


// How one side has each base face: kept when its partner has the same corners in cyclic
// order (up to vertex moves). A kept face whose values changed (texcoords, normals, face
// columns, object, group, material, smoothing) is an attribute edit of that side, which
// merges with the other side's geometry edits (see settle_attributes).
struct FaceKeep {
  std::vector<int32_t> rotation;    // per base face: the partner's corner offset, or -1
  std::vector<uint8_t> attributes;  // per kept base face: a value changed
};

FaceKeep keep_faces(const Mesh& base, const Mesh& side, const Matching& m, const ElementChange& change) {
  const uint32_t nbf = uint32_t(base.face_count());
  FaceKeep keep{std::vector<int32_t>(nbf, -1), std::vector<uint8_t>(nbf, 0)};
  for (uint32_t f = 0; f < nbf; ++f) {
    int32_t g = m.face_a_to_b[f];
    const uint32_t n = base.face_size(f);
    if (g == kUnmatched || side.face_size(g) != n) continue;
    const uint32_t bo = base.face_offsets[f], so = side.face_offsets[g];
    for (uint32_t r = 0; r < n; ++r) {
      bool ok = true;
      for (uint32_t k = 0; k < n && ok; ++k)
        ok = m.vertex_b_to_a[side.corner_vertices[so + (k + r) % n]] == int32_t(base.corner_vertices[bo + k]);
      if (!ok) continue;
      const bool attributes = change.face(f, uint32_t(g), r).any();
      // Of several rotations (repeated corners), one without an attribute change wins.
      if (keep.rotation[f] < 0 || (keep.attributes[f] && !attributes)) {
        keep.rotation[f] = int32_t(r);
        keep.attributes[f] = attributes;
      }
      if (!attributes) break;
    }
  }
  return keep;
}

// Attribute edits of kept faces merge with the other side's geometry edits. They overlap
// where the other side does not keep the face, or changed its attributes too and
// differently: such a face is taken as replaced (not kept) by the sides involved, so that
// the regions of step 4 settle it as any other overlap.
void settle_attributes(const Mesh& base, FaceKeep (&keep)[2], const Matching& ours, const Matching& theirs,
                       const ElementChange& sides_change) {
  for (uint32_t f = 0; f < base.face_count(); ++f) {
    const int32_t ro = keep[0].rotation[f], rt = keep[1].rotation[f];
    bool drop[2] = {ro >= 0 && keep[0].attributes[f] && rt < 0, rt >= 0 && keep[1].attributes[f] && ro < 0};
    if (ro >= 0 && rt >= 0 && keep[0].attributes[f] && keep[1].attributes[f]) {
      const uint32_t n = base.face_size(f);
      drop[0] = drop[1] = sides_change.face(uint32_t(ours.face_a_to_b[f]), uint32_t(theirs.face_a_to_b[f]),
                                            uint32_t(rt - ro + int32_t(n)) % n).any();
    }
    for (int s = 0; s < 2; ++s)
      if (drop[s]) keep[s].rotation[f] = -1;
  }
}

SideEdits find_edits(const Mesh& base, const Mesh& side, Matching matching, const FaceKeep& keep,
                     const ElementChange& change) {
  SideEdits e;
  e.side = &side;
  e.match = std::move(matching);
  Matching& m = e.match;
  const uint32_t nbv = uint32_t(base.vertex_count()), nbf = uint32_t(base.face_count());
  const uint32_t nsv = uint32_t(side.vertex_count()), nsf = uint32_t(side.face_count());
  std::vector<uint8_t> kept(nbf, 0);
  e.face_attributes.assign(nbf, 0);
  for (uint32_t f = 0; f < nbf; ++f) {
    kept[f] = keep.rotation[f] >= 0;
    e.face_attributes[f] = kept[f] && keep.attributes[f];
  }
  // A vertex match that no kept face carries (every base face of the vertex deleted,
  // every side face of its partner added) says nothing about identity, only about
  // position: the matcher may pair leftovers far apart. Such a vertex is deleted and its
  // partner added, so an edit here and one elsewhere stay apart. The two stay one edit of
  // this side, though (joined below): what replaced the faces goes where they go, so a
  // region both sides replaced differently conflicts instead of getting both versions.
  std::vector<std::pair<uint32_t, uint32_t>> dropped;
  {
    std::vector<uint8_t> base_has_kept(nbv, 0), side_has_kept(nsv, 0), base_has_face(nbv, 0), side_has_face(nsv, 0);
    for (uint32_t f = 0; f < nbf; ++f)
      for (uint32_t k = base.face_offsets[f]; k < base.face_offsets[f + 1]; ++k) {
        base_has_face[base.corner_vertices[k]] = 1;
        if (kept[f]) base_has_kept[base.corner_vertices[k]] = 1;
      }
    for (uint32_t g = 0; g < nsf; ++g) {
      int32_t f = m.face_b_to_a[g];
      bool k_g = f != kUnmatched && kept[f] && m.face_a_to_b[f] == int32_t(g);
      for (uint32_t k = side.face_offsets[g]; k < side.face_offsets[g + 1]; ++k) {
        side_has_face[side.corner_vertices[k]] = 1;
        if (k_g) side_has_kept[side.corner_vertices[k]] = 1;
      }
    }
    e.unpaired.assign(nbv, kUnmatched);
    for (uint32_t v = 0; v < nbv; ++v) {
      int32_t w = m.vertex_a_to_b[v];
      if (w == kUnmatched || base_has_kept[v] || side_has_kept[w] || !base_has_face[v] || !side_has_face[w]) continue;
      e.unpaired[v] = w;
      m.vertex_a_to_b[v] = kUnmatched;
      m.vertex_b_to_a[w] = kUnmatched;
      dropped.emplace_back(v, uint32_t(w));
    }
  }
  // moved: position or vertex values (a vertex whose colour alone changed is edited too)
  std::vector<uint8_t> moved(nbv, 0), vdeleted(nbv, 0);
  for (uint32_t v = 0; v < nbv; ++v) {
    int32_t w = m.vertex_a_to_b[v];
    if (w == kUnmatched) vdeleted[v] = 1;
    else if (change.vertex(v, uint32_t(w)).any()) moved[v] = 1;
  }
  // Union-find nodes: base vertices, then side vertices (only unmatched ones are used).
  auto node_of_side = [&](uint32_t w) -> uint32_t {
    int32_t v = m.vertex_b_to_a[w];
    return v == kUnmatched ? nbv + w : uint32_t(v);
  };
  UnionFind uf(size_t(nbv) + nsv);
  for (auto [v, w] : dropped) uf.unite(v, nbv + w);
  std::vector<uint8_t> touched(size_t(nbv) + nsv, 0);
  e.face_deleted.assign(nbf, 0);
  e.face_edited.assign(nbf, 0);
  e.face_added.assign(nsf, 0);
  for (uint32_t f = 0; f < nbf; ++f) {
    const uint32_t b = base.face_offsets[f], end = base.face_offsets[f + 1];
    bool edited = !kept[f];
    e.face_deleted[f] = edited;
    for (uint32_t c = b; c < end && !edited; ++c) edited = moved[base.corner_vertices[c]];
    if (!edited) continue;
    e.face_edited[f] = 1;
    for (uint32_t c = b; c < end; ++c) {
      touched[base.corner_vertices[c]] = 1;
      uf.unite(base.corner_vertices[b], base.corner_vertices[c]);
    }
  }
  for (uint32_t g = 0; g < nsf; ++g) {
    int32_t f = m.face_b_to_a[g];
    if (f != kUnmatched && !e.face_deleted[f]) continue;
    e.face_added[g] = 1;
    const uint32_t b = side.face_offsets[g], end = side.face_offsets[g + 1];
    for (uint32_t c = b; c < end; ++c) {
      uint32_t node = node_of_side(side.corner_vertices[c]);
      touched[node] = 1;
      uf.unite(node_of_side(side.corner_vertices[b]), node);
    }
  }
  e.vertex_changed.assign(nbv, 0);
  for (uint32_t v = 0; v < nbv; ++v)
    if (moved[v] || vdeleted[v]) touched[v] = e.vertex_changed[v] = 1;
  std::vector<int32_t> group_of_root(touched.size(), -1);
  std::vector<int32_t> node_group(touched.size(), -1);
  for (uint32_t n = 0; n < touched.size(); ++n) {
    if (!touched[n]) continue;
    uint32_t r = uf.find(n);
    if (group_of_root[r] < 0) group_of_root[r] = int32_t(e.groups++);
    node_group[n] = group_of_root[r];
  }
  e.vertex_group.assign(node_group.begin(), node_group.begin() + nbv);
  e.side_vertex_group.assign(node_group.begin() + nbv, node_group.end());
  e.base_face_group.assign(nbf, -1);
  for (uint32_t f = 0; f < nbf; ++f)
    if (e.face_edited[f]) e.base_face_group[f] = node_group[base.corner_vertices[base.face_offsets[f]]];
  e.side_face_group.assign(nsf, -1);
  for (uint32_t g = 0; g < nsf; ++g)
    if (e.face_added[g] && side.face_size(g) > 0)
      e.side_face_group[g] = node_group[node_of_side(side.corner_vertices[side.face_offsets[g]])];
  return e;
}

// A face of a side as the cycle of its corner positions, rotated to start at the
// smallest, with the face and the corner it starts at, so that faces of equal cycles can
// be compared corner by corner.
using Cycle = std::vector<Vec3>;
struct FaceOutcome {
  Cycle cycle;
  uint32_t face, start;
  bool kept;  // a kept partner of a base face: its values are an attribute edit, merged apart
  bool operator<(const FaceOutcome& o) const { return cycle < o.cycle || (cycle == o.cycle && face < o.face); }
};
FaceOutcome outcome_of(const Mesh& m, uint32_t f, bool kept = false) {
  FaceOutcome o{{}, f, 0, kept};
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
    Vec3 p = position(m, m.corner_vertices[k]);
    for (double& x : p) x += 0.0;  // -0 becomes 0, so ties rotate alike
    o.cycle.push_back(p);
  }
  if (o.cycle.empty()) return o;
  auto first = std::min_element(o.cycle.begin(), o.cycle.end());
  o.start = uint32_t(first - o.cycle.begin());
  std::rotate(o.cycle.begin(), first, o.cycle.end());
  return o;
}

// Whether ours' and theirs' faces (each sorted) are the same: the same corner positions
// and, corner by corner, the same attributes (but for two kept partners of one base face,
// whose attribute edits settle_attributes and the output's takes_theirs_values merge).
bool same_outcome(const std::vector<FaceOutcome>& ours, const std::vector<FaceOutcome>& theirs,
                  const ElementChange& change) {
  if (ours.size() != theirs.size()) return false;
  for (size_t i = 0; i < ours.size(); ++i) {
    const FaceOutcome &o = ours[i], &t = theirs[i];
    if (o.cycle != t.cycle) return false;
    const uint32_t n = uint32_t(o.cycle.size());
    if (n && !(o.kept && t.kept) && change.face(o.face, t.face, (t.start + n - o.start) % n).any()) return false;
  }
  return true;
}

constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

// What each side has in each region, for telling identical outcomes from conflicts.
struct RegionOutcomes {
  std::vector<uint32_t> first_vertex;  // the region's smallest base vertex, or kNoVertex
  std::vector<uint8_t> differs;        // mixed, and a base vertex's outcome differs
  // Mixed regions that do not differ: the faces each side has there (kept partners of the
  // region's base faces and added faces).
  std::vector<std::vector<FaceOutcome>> faces[2];
  // Regions touching no base vertex: the faces each side added apart from base.
  std::vector<std::vector<FaceOutcome>> detached[2];
};

RegionOutcomes region_outcomes(const Mesh& base, const SideEdits (&edits)[2], Regions& regions,
                               const ElementChange& sides_change) {
  const uint32_t nbv = uint32_t(base.vertex_count()), nbf = uint32_t(base.face_count());
  RegionOutcomes o;
  o.first_vertex.assign(regions.size(), kNoVertex);
  o.differs.assign(regions.size(), 0);
  for (int s = 0; s < 2; ++s) {
    o.faces[s].resize(regions.size());
    o.detached[s].resize(regions.size());
  }
  // Vertex states: deleted by both, or at the same place with the same values on both.
  for (uint32_t v = 0; v < nbv; ++v) {
    int32_t wo = edits[0].match.vertex_a_to_b[v], wt = edits[1].match.vertex_a_to_b[v];
    bool same = (wo == kUnmatched && wt == kUnmatched) ||
                (wo != kUnmatched && wt != kUnmatched && !sides_change.vertex(uint32_t(wo), uint32_t(wt)).any());
    for (int s = 0; s < 2; ++s) {
      if (edits[s].vertex_group[v] < 0) continue;
      uint32_t r = regions.of(s, edits[s].vertex_group[v]);
      o.first_vertex[r] = std::min(o.first_vertex[r], v);
      if (regions.mixed(r) && !same) o.differs[r] = 1;
    }
  }
  for (int s = 0; s < 2; ++s) {
    const Mesh& side = *edits[s].side;
    const Matching& m = edits[s].match;
    for (uint32_t f = 0; f < nbf; ++f) {
      if (edits[s].face_deleted[f]) continue;
      int64_t r = regions.of_base_face(f);
      if (r < 0 || !regions.mixed(uint32_t(r)) || o.differs[r]) continue;
      o.faces[s][r].push_back(outcome_of(side, uint32_t(m.face_a_to_b[f]), true));
    }
    for (uint32_t g = 0; g < side.face_count(); ++g) {
      if (!edits[s].face_added[g] || edits[s].side_face_group[g] < 0) continue;
      uint32_t r = regions.of(s, edits[s].side_face_group[g]);
      if (regions.mixed(r) && !o.differs[r]) o.faces[s][r].push_back(outcome_of(side, g));
      if (o.first_vertex[r] == kNoVertex) o.detached[s][r].push_back(outcome_of(side, g));
    }
  }
  for (int s = 0; s < 2; ++s)
    for (uint32_t r = 0; r < regions.size(); ++r) {
      std::sort(o.faces[s][r].begin(), o.faces[s][r].end());
      std::sort(o.detached[s][r].begin(), o.detached[s][r].end());
    }
  return o;
}


// Chooses each region's side; conflicts are numbered by their region's first base vertex.
RegionChoice choose_sides(Regions& regions, const RegionOutcomes& o, const ElementChange& sides_change,
                          const MergeOptions& options, MergeResult& result) {
  RegionChoice choice{std::vector<int8_t>(regions.size(), -1), std::vector<int32_t>(regions.size(), -1)};
  std::vector<uint32_t> roots;
  for (uint32_t r = 0; r < regions.size(); ++r)
    if (regions.is_root(r)) roots.push_back(r);
  std::stable_sort(roots.begin(), roots.end(),
                   [&](uint32_t a, uint32_t b) { return o.first_vertex[a] < o.first_vertex[b]; });
  // Parts both sides added apart from base are compared whole: the same part is added once.
  std::vector<const std::vector<FaceOutcome>*> ours_detached;
  for (uint32_t r : roots)
    if (regions.has(0, r) && !o.detached[0][r].empty()) ours_detached.push_back(&o.detached[0][r]);
  std::vector<uint8_t> ours_detached_used(ours_detached.size(), 0);
  for (uint32_t r : roots) {
    if (!regions.mixed(r)) {
      choice.side[r] = regions.has(0, r) ? 0 : 1;
      if (choice.side[r] == 1 && !o.detached[1][r].empty())
        for (size_t i = 0; i < ours_detached.size(); ++i)
          if (!ours_detached_used[i] && same_outcome(*ours_detached[i], o.detached[1][r], sides_change)) {
            ours_detached_used[i] = 1;
            choice.side[r] = 0;  // ours' copy is the one added
            ++result.identical_regions;
            break;
          }
      continue;
    }
    if (!o.differs[r] && same_outcome(o.faces[0][r], o.faces[1][r], sides_change)) {
      choice.side[r] = 0;
      ++result.identical_regions;
      continue;
    }
    MergeConflict c;
    c.number = uint32_t(result.conflicts.size() + 1);
    c.taken = c.number <= options.conflict_choices.size() ? options.conflict_choices[c.number - 1]
                                                          : options.conflict_default;
    choice.side[r] = c.taken == Side::Ours ? 0 : 1;
    choice.conflict_of[r] = int32_t(result.conflicts.size());
    result.conflicts.push_back(c);
  }
  return choice;
}

// Each conflict's face counts and box.
void measure_conflicts(const Mesh& base, const SideEdits (&edits)[2], Regions& regions, const RegionChoice& choice,
                       MergeResult& result) {
  if (result.conflicts.empty()) return;
  for (uint32_t f = 0; f < base.face_count(); ++f) {
    int64_t r = regions.of_base_face(f);
    if (!choice.conflicted(r)) continue;
    MergeConflict& c = result.conflicts[choice.conflict_of[r]];
    ++c.base_faces;
    for (uint32_t k = base.face_offsets[f]; k < base.face_offsets[f + 1]; ++k) c.box.add(position(base, base.corner_vertices[k]));
    if (!edits[0].face_deleted[f]) ++c.ours_faces;
    if (!edits[1].face_deleted[f]) ++c.theirs_faces;
  }
  for (int s = 0; s < 2; ++s) {
    const Mesh& side = *edits[s].side;
    for (uint32_t g = 0; g < side.face_count(); ++g) {
      if (edits[s].side_face_group[g] < 0) continue;
      uint32_t r = regions.of(s, edits[s].side_face_group[g]);
      if (!choice.conflicted(r)) continue;
      MergeConflict& c = result.conflicts[choice.conflict_of[r]];
      ++(s == 0 ? c.ours_faces : c.theirs_faces);
      for (uint32_t k = side.face_offsets[g]; k < side.face_offsets[g + 1]; ++k)
        c.box.add(position(side, side.corner_vertices[k]));
    }
  }
}

// Whether kept base face f, which starts with ours' values, takes theirs': where theirs'
// attribute edit changed them, unless ours' edit of them stands or the face lies in a
// conflict taken from ours; and where ours' edit lies in a conflict taken from theirs.
// Both sides' edits of one face are the same when both stand (settle_attributes).
bool takes_theirs_values(const SideEdits (&edits)[2], Regions& regions, const RegionChoice& choice, uint32_t f) {
  const int64_t r = regions.of_base_face(f);
  const bool taken_ours = choice.conflicted(r) && choice.side[r] == 0;
  const bool taken_theirs = choice.conflicted(r) && choice.side[r] == 1;
  if (edits[0].face_attributes[f]) return taken_theirs;
  return edits[1].face_attributes[f] && !taken_ours;
}

// Step 5: ours' faces in ours' order, less those the merge removes, then the faces theirs
// brings, in theirs' order (see MeshMerge.h).
MergedSources build_merged(const Mesh& base, const Mesh& ours, const Mesh& theirs, const SideEdits (&edits)[2],
                           Regions& regions, const RegionChoice& choice, const ElementChange& sides_change,
                           MergeResult& result) {
  const uint32_t nbv = uint32_t(base.vertex_count());
  auto applied = [&](int s, int32_t group) { return choice.applied(regions, s, group); };
  const SideEdits &eo = edits[0], &et = edits[1];
  const Matching &mo = eo.match, &mt = et.match;
  MergedSources src;
  geometry::MeshBuilder out(ours);
  out.add_material_libraries(theirs);
  // The side whose applied edit decides base vertex v, or -1 (neither: base's values).
  auto side_at = [&](uint32_t v) { return applied(0, eo.vertex_group[v]) ? 0 : applied(1, et.vertex_group[v]) ? 1 : -1; };
  src.vertex_source.assign(nbv, {-1, 0});
  std::vector<uint32_t> vertex_of(nbv, kNone);                     // base vertex -> builder vertex
  // Ours' vertices the merge leaves unused (theirs' applied edit deletes them, or ours'
  // edit that made them is not taken): theirs' new vertices take their places first, so
  // that ours' other vertices keep their indices (a patch made again changes those lines
  // only). No face of the result uses them; polylines are not edited, so a vertex one
  // uses keeps its place.
  std::vector<uint8_t> vacant(ours.vertex_count(), 0);
  std::vector<uint32_t> vacated;
  std::vector<uint8_t> on_polyline(ours.vertex_count(), 0);
  for (const Polyline& p : ours.polylines)
    for (uint32_t x : p.vertices) on_polyline[x] = 1;
  auto vacate = [&](uint32_t u) {
    if (on_polyline[u]) return out.remove_vertex(u);
    vacant[u] = 1;
    vacated.push_back(u);
  };
  for (uint32_t u = 0; u < ours.vertex_count(); ++u)
    if (mo.vertex_b_to_a[u] == kUnmatched && eo.side_vertex_group[u] >= 0 && !applied(0, eo.side_vertex_group[u]))
      vacate(u);
  for (uint32_t v = 0; v < nbv; ++v) {
    const int s = side_at(v);
    const int32_t u = mo.vertex_a_to_b[v], w = mt.vertex_a_to_b[v];
    if (s >= 0 && edits[s].match.vertex_a_to_b[v] != kUnmatched) src.vertex_source[v] = {int8_t(s), edits[s].match.vertex_a_to_b[v]};
    if (u == kUnmatched) continue;  // ours deleted it: made again if a face needs it
    vertex_of[v] = uint32_t(u);
    if (s == 1 && w == kUnmatched) vacate(uint32_t(u));
    else if (s == 1 && (et.vertex_changed[v] || eo.vertex_changed[v])) out.set_vertex(uint32_t(u), theirs, uint32_t(w));
    else if (s < 0 && eo.vertex_changed[v]) out.set_vertex(uint32_t(u), base, v);  // ours' edit not taken
  }
  size_t next_vacated = 0;
  // A new vertex with `from`'s vertex x, in ours' vertex `prefer`'s place when that is
  // vacant (the vertex ours made of the same base vertex), else in the next vacant one.
  auto new_vertex = [&](const Mesh& from, uint32_t x, int32_t prefer) {
    uint32_t u = kNone;
    if (prefer != kUnmatched && vacant[prefer]) u = uint32_t(prefer);
    while (u == kNone && next_vacated < vacated.size())
      if (vacant[vacated[next_vacated++]]) u = vacated[next_vacated - 1];
    if (u == kNone) return out.add_vertex(from, x);
    vacant[u] = 0;
    out.set_vertex(u, from, x);
    return u;
  };
  std::vector<int32_t> unpaired_base(theirs.vertex_count(), kUnmatched);  // inverse of et.unpaired
  for (uint32_t v = 0; v < nbv; ++v)
    if (et.unpaired[v] != kUnmatched) unpaired_base[et.unpaired[v]] = int32_t(v);
  // Ours' vertex of the base vertex a new vertex w of theirs was paired with, if any.
  auto ours_partner_of_theirs = [&](uint32_t w) {
    const int32_t v = unpaired_base[w];
    if (v == kUnmatched) return kUnmatched;
    return mo.vertex_a_to_b[v] != kUnmatched ? mo.vertex_a_to_b[v] : eo.unpaired[v];
  };
  auto base_vertex = [&](uint32_t v) {
    if (vertex_of[v] == kNone) {
      const int32_t w = mt.vertex_a_to_b[v];
      vertex_of[v] = side_at(v) == 1 && w != kUnmatched ? new_vertex(theirs, uint32_t(w), eo.unpaired[v])
                                                         : new_vertex(base, v, eo.unpaired[v]);
    }
    return vertex_of[v];
  };
  std::vector<uint32_t> corners;
  for (uint32_t g = 0; g < ours.face_count(); ++g) {
    const uint32_t f = eo.face_added[g] ? 0 : uint32_t(mo.face_b_to_a[g]);
    const bool keep = eo.face_added[g] ? applied(0, eo.side_face_group[g])
                                        : !(et.face_deleted[f] && applied(1, et.base_face_group[f]));
    if (!keep) {
      out.remove_face(g);
    } else if (!eo.face_added[g] && ours.face_size(g) && takes_theirs_values(edits, regions, choice, f)) {
      // Theirs keeps it: its values, in ours' place. Values within the tolerance of ours'
      // stay ours' (their text too), so a re-export's rounding does not rewrite them.
      const uint32_t gt = uint32_t(mt.face_a_to_b[f]);
      corners.clear();
      uint32_t rotation = 0;
      const uint32_t first_base = uint32_t(mo.vertex_b_to_a[ours.corner_vertices[ours.face_offsets[g]]]);
      for (uint32_t k = theirs.face_offsets[gt]; k < theirs.face_offsets[gt + 1]; ++k) {
        const uint32_t v = uint32_t(mt.vertex_b_to_a[theirs.corner_vertices[k]]);
        if (v == first_base) rotation = k - theirs.face_offsets[gt];
        corners.push_back(base_vertex(v));
      }
      const matching::FaceChange ch = sides_change.face(g, gt, rotation);
      out.replace_face(g, theirs, gt, corners,
                       {!ch.texcoords, !ch.normals, !(ch.colour || ch.columns),
                        !(ch.object || ch.group || ch.material || ch.smoothing)});
    }
  }
  std::vector<MergedSources::Face> appended;
  std::vector<uint32_t> new_id(theirs.vertex_count(), kNone);  // theirs' own vertices, not welded
  for (uint32_t g = 0; g < theirs.face_count(); ++g) {
    if (et.face_added[g]) {
      if (!applied(1, et.side_face_group[g])) continue;
      appended.push_back({g, 1});
    } else {
      const uint32_t f = uint32_t(mt.face_b_to_a[g]);
      // A base face ours deleted where ours' edit is not taken and theirs keeps it.
      if (!eo.face_deleted[f] || applied(0, eo.base_face_group[f])) continue;
      appended.push_back({f, -1});
    }
    corners.clear();
    for (uint32_t k = theirs.face_offsets[g]; k < theirs.face_offsets[g + 1]; ++k) {
      const uint32_t w = theirs.corner_vertices[k];
      const int32_t v = mt.vertex_b_to_a[w];
      if (v != kUnmatched) corners.push_back(base_vertex(uint32_t(v)));
      else if (new_id[w] == kNone) corners.push_back(new_id[w] = new_vertex(theirs, w, ours_partner_of_theirs(w)));
      else corners.push_back(new_id[w]);
    }
    out.add_face(theirs, g, corners);
  }
  for (uint32_t u : vacated)
    if (vacant[u]) out.remove_vertex(u);
  // A used vertex is never dropped, so no face can point at a missing vertex even if the
  // two sides disagree about it.
  result.mesh = out.finish(geometry::MeshBuilder::Compaction::Unused);
  for (uint32_t g = 0; g < ours.face_count(); ++g)
    if (out.result_face(g) != kNone)
      src.faces.push_back(eo.face_added[g] ? MergedSources::Face{g, 0} : MergedSources::Face{uint32_t(mo.face_b_to_a[g]), -1});
  src.faces.insert(src.faces.end(), appended.begin(), appended.end());
  src.merged_vertex.resize(nbv);
  for (uint32_t v = 0; v < nbv; ++v) src.merged_vertex[v] = vertex_of[v] == kNone ? kNone : out.result_vertex(vertex_of[v]);
  result.from_ours.vertices.resize(ours.vertex_count());
  for (uint32_t u = 0; u < ours.vertex_count(); ++u) result.from_ours.vertices[u] = out.result_vertex(u);
  result.from_ours.faces.resize(ours.face_count());
  for (uint32_t g = 0; g < ours.face_count(); ++g) result.from_ours.faces[g] = out.result_face(g);
  return src;
}

}  // namespace

MergeResult detail::merge_in_one_frame(const distance::MeshGraph& gb, const distance::MeshGraph& go,
                                       const distance::MeshGraph& gt, const MergeOptions& options) {
  const Mesh &base = *gb.mesh, &ours = *go.mesh, &theirs = *gt.mesh;
  MergeResult result;
  // 1. Matchings, sharing base's graph.
  Matching mo = matching::match_graphs(gb, go, options.match);
  Matching mt = matching::match_graphs(gb, gt, options.match);
  // 2-3. Edits and groups per side.
  const ElementChange changes[2] = {ElementChange(base, ours, options.tolerance),
                                    ElementChange(base, theirs, options.tolerance)};
  const ElementChange sides_change(ours, theirs, options.tolerance);
  FaceKeep keep[2] = {keep_faces(base, ours, mo, changes[0]), keep_faces(base, theirs, mt, changes[1])};
  settle_attributes(base, keep, mo, mt, sides_change);
  const SideEdits edits[2] = {find_edits(base, ours, std::move(mo), keep[0], changes[0]),
                              find_edits(base, theirs, std::move(mt), keep[1], changes[1])};
  result.ours_groups = edits[0].groups;
  result.theirs_groups = edits[1].groups;
  // 4. Regions, identical outcomes and conflicts.
  Regions regions(edits, uint32_t(base.vertex_count()), uint32_t(base.face_count()));
  const RegionChoice choice =
      choose_sides(regions, region_outcomes(base, edits, regions, sides_change), sides_change, options, result);
  measure_conflicts(base, edits, regions, choice, result);
  // 5. The merged mesh, and labels for pictures from the edits, regions and sources.
  const MergedSources src = build_merged(base, ours, theirs, edits, regions, choice, sides_change, result);
  label_inputs(base, edits, regions, choice, result.labels);
  label_merged(base, edits, regions, choice, src, result.mesh.vertex_count(), result.labels);
  return result;
}

}  // namespace mvcs::core::merge
