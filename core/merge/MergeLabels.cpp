#include "core/merge/MergeSteps.h"

#include "core/distance/MeshGraph.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::merge::detail {
namespace {

using distance::kUnmatched;
using geometry::position;

constexpr uint8_t kEditedBit[2] = {kFaceEditedByOurs, kFaceEditedByTheirs};
constexpr uint8_t kMovedBit[2] = {kFaceMovedByOurs, kFaceMovedByTheirs};
constexpr double VertexMove::*kMoveOf[2] = {&VertexMove::ours, &VertexMove::theirs};

double move_distance(const Mesh& a, uint32_t va, const Mesh& b, uint32_t vb) {
  return geometry::distance(position(a, va), position(b, vb));
}

}  // namespace

// Labels of base's, ours' and theirs' faces and vertices.
void label_inputs(const Mesh& base, const SideEdits (&edits)[2], Regions& regions, const RegionChoice& choice,
                  MergeLabels& labels) {
  const uint32_t nbv = uint32_t(base.vertex_count()), nbf = uint32_t(base.face_count());
  labels.base_faces.assign(nbf, 0);
  labels.base_conflicts.assign(nbf, 0);
  for (uint32_t f = 0; f < nbf; ++f) {
    uint8_t bits = 0;
    for (int s = 0; s < 2; ++s)
      if (edits[s].face_deleted[f]) bits |= kEditedBit[s];
      else if (edits[s].face_edited[f]) bits |= kMovedBit[s];
    labels.base_conflicts[f] = choice.number(regions.of_base_face(f));
    if (labels.base_conflicts[f]) bits |= kFaceInConflict;
    labels.base_faces[f] = bits;
  }
  std::vector<uint8_t>* side_faces[2] = {&labels.ours_faces, &labels.theirs_faces};
  std::vector<uint32_t>* side_conflicts[2] = {&labels.ours_conflicts, &labels.theirs_conflicts};
  for (int s = 0; s < 2; ++s) {
    const Mesh& side = *edits[s].side;
    const Matching& m = edits[s].match;
    std::vector<uint8_t>& bits = *side_faces[s];
    std::vector<uint32_t>& conflicts = *side_conflicts[s];
    bits.assign(side.face_count(), 0);
    conflicts.assign(side.face_count(), 0);
    for (uint32_t g = 0; g < side.face_count(); ++g) {
      if (edits[s].face_added[g]) {
        bits[g] = kEditedBit[s];
        int32_t group = edits[s].side_face_group[g];
        if (group >= 0) conflicts[g] = choice.number(regions.of(s, group));
      } else {
        int32_t f = m.face_b_to_a[g];  // matched and kept, since not added
        if (edits[s].face_edited[f]) bits[g] |= kMovedBit[s];
        conflicts[g] = labels.base_conflicts[f];
      }
      if (conflicts[g]) bits[g] |= kFaceInConflict;
    }
  }
  labels.base_vertices.assign(nbv, {});
  labels.ours_vertices.assign(edits[0].side->vertex_count(), {});
  labels.theirs_vertices.assign(edits[1].side->vertex_count(), {});
  std::vector<VertexMove>* side_vertices[2] = {&labels.ours_vertices, &labels.theirs_vertices};
  for (uint32_t v = 0; v < nbv; ++v)
    for (int s = 0; s < 2; ++s) {
      int32_t w = edits[s].match.vertex_a_to_b[v];
      if (w == kUnmatched || !edits[s].vertex_changed[v]) continue;  // changed and matched: moved
      double d = move_distance(base, v, *edits[s].side, uint32_t(w));
      labels.base_vertices[v].*kMoveOf[s] = d;
      (*side_vertices[s])[w].*kMoveOf[s] = d;
    }
}

// Labels of the merged mesh's faces and vertices.
void label_merged(const Mesh& base, const SideEdits (&edits)[2], Regions& regions, const RegionChoice& choice,
                  const MergedSources& src, size_t merged_vertices, MergeLabels& labels) {
  labels.merged_faces.assign(src.faces.size(), 0);
  labels.merged_conflicts.assign(src.faces.size(), 0);
  labels.merged_origins.assign(src.faces.size(), FaceOrigin::Base);
  for (size_t i = 0; i < src.faces.size(); ++i) {
    const MergedSources::Face& face = src.faces[i];
    uint8_t bits = 0;
    int64_t r;
    int from = -1;  // the side whose applied edit made or moved the face
    if (face.side < 0) {
      for (int s = 0; s < 2; ++s)
        if (edits[s].face_edited[face.face] && choice.applied(regions, s, edits[s].base_face_group[face.face])) {
          bits |= kMovedBit[s];
          from = s;
        }
      r = regions.of_base_face(face.face);
    } else {
      from = face.side;
      bits = kEditedBit[from];
      r = regions.of(from, edits[from].side_face_group[face.face]);
    }
    FaceOrigin origin = from < 0 ? FaceOrigin::Base : from == 0 ? FaceOrigin::Ours : FaceOrigin::Theirs;
    if (choice.conflicted(r)) {
      bits |= kFaceInConflict;
      origin = choice.side[r] == 0 ? FaceOrigin::ConflictOurs : FaceOrigin::ConflictTheirs;
      labels.merged_conflicts[i] = choice.number(r);
    }
    labels.merged_faces[i] = bits;
    labels.merged_origins[i] = origin;
  }
  labels.merged_vertices.assign(merged_vertices, {});
  for (uint32_t v = 0; v < base.vertex_count(); ++v) {
    auto [s, w] = src.vertex_source[v];
    if (src.merged_vertex[v] == kNone || s < 0 || !edits[s].vertex_changed[v]) continue;
    labels.merged_vertices[src.merged_vertex[v]].*kMoveOf[s] = move_distance(base, v, *edits[s].side, uint32_t(w));
  }
}

}  // namespace mvcs::core::merge::detail
