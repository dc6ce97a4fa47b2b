// MeshGit's three-way mesh merge (thesis ch. 4.6): the edits that take `base` to `ours`
// and to `theirs`, found with the matching core, applied together to `base`.
//
// The pipeline, all deterministic:
//  0. Frames (core/matching/Alignment.h, unless match.align.enabled is false). When one
//     side turned, rescaled, mirrored or moved the whole mesh and the other did not,
//     base and the other side are carried into that side's frame first (positions the
//     transform lands within round-off of that side's vertices take those exact
//     positions), so the other side's edit comes out under the transform and the merge
//     is clean where the edits are apart. Both sides transforming alike: base is carried
//     into their frame. Both transforming differently: merged in base's frame, which
//     conflicts, and MergeResult::transforms names both.
//  1. Match base->ours and base->theirs (core/matching/MeshMatching.h).
//  2. Each side's edits, in base terms: base faces deleted (unmatched, or matched with
//     corners out of cyclic order), side faces added (the same, seen from the side), base
//     vertices deleted (unmatched) and moved (matched, with a changed position or vertex
//     column value). "Changed" is the one notion of core/matching/ElementChange.h (by
//     value, 0 and -0 alike, normals and texcoords within MergeOptions::tolerance). A
//     base face with a moved corner is edited. A kept face whose values changed
//     (texcoords, normals, face columns such as a colour, object, group, material,
//     smoothing) is an attribute edit: it joins no group and merges with the other
//     side's moves of its corners (positions from one side, face values from the other),
//     unless the other side deletes the face or changed its values too, differently;
//     then the face counts as deleted by the sides involved, so it conflicts below.
//  3. Groups: the edited elements of one side joined through shared vertices (a side
//     vertex matched to a base vertex counts as that vertex). A group uses the base
//     vertices of its elements and changes the ones it moves or deletes.
//  4. Regions: groups of both sides joined when they edit the same base face or one
//     changes a base vertex the other uses (sharing an unchanged vertex, such as a pole
//     both edits' faces reach, is no overlap: both keep it where it is).
//     A region with groups of one side only is applied. A region with groups of both
//     sides is applied from ours without conflict when both sides have the identical
//     outcome there (the same faces by corner positions with the same attributes, those
//     of kept faces merged as attribute edits instead, each
//     base vertex deleted by both or at the same place with the same vertex values);
//     otherwise it is a conflict, applied from the side `MergeOptions` chooses for it
//     (ours by default) and reported. A part that both sides added apart from base
//     (touching no base vertex) with the same faces, so compared, is added once.
//  5. Output, in ours' layout: ours' faces in ours' order, less those the merge removes
//     (a base face theirs' applied edit deleted or replaced; an ours-added face of a
//     region taken from theirs), then what theirs brings, in theirs' order: its added
//     faces of applied regions, and base faces ours deleted in a region taken from theirs.
//     Vertices: ours' vertices in ours' order (dropped only when the merge leaves them
//     unused, or theirs' applied edit deleted them), then the new ones in order of first
//     use. A vertex takes theirs' values where theirs' edit is applied, base's where
//     ours' edit of it is not, and keeps ours' otherwise. A kept face takes the values
//     of the side whose attribute edit changed them, unless it is in a conflict taken
//     from the other side. Texcoord and normal pools are
//     ours', with theirs' values appended only where ours has no equal entry. Nothing is
//     welded by position: a side's distinct vertices stay
//     distinct (seams, split normals). A vertex match that no kept face carries (all of
//     the vertex's base faces deleted, all its partner's faces added) is taken as a
//     deletion and an addition, both in one group of that side. Added faces carry their side's per-corner
//     texcoord and normal values, group, material, object, smoothing and face columns.
//     Vertices in applied edits take their side's vertex columns (colours, normals).
//     File-level fields (format, encoding, header, comments, PLY layout) are ours'.
//
// Guarantees: no face points at a missing vertex; no vertex is orphaned by the merge;
// no face is added twice (identical regions are applied once).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/Mesh.h"
#include "core/geometry/Box.h"
#include "core/matching/ElementChange.h"
#include "core/matching/MeshMatching.h"

namespace mvcs::core::merge {

enum class Side : uint8_t { Ours = 0, Theirs = 1 };

struct MergeOptions {
  matching::MatchOptions match;  // for both matchings
  // Normals and texcoords closer than this are the same for every "changed" of the merge
  // (edits, identical outcomes): an exporter's rounding (Blender writes normals with 4
  // decimals) is no edit. Absolute, per component; config merge.normalTolerance and
  // merge.uvTolerance.
  matching::AttributeTolerance tolerance{1e-3, 1e-5};
  Side conflict_default = Side::Ours;  // which side a conflict takes
  // Per conflict (index = number - 1), overriding conflict_default; may be shorter.
  std::vector<Side> conflict_choices;
};

struct MergeConflict {
  uint32_t number = 0;      // 1-based, in order of the region's first base vertex
  size_t base_faces = 0;    // base faces either side edited in the region
  size_t ours_faces = 0;    // faces of ours in the region (added or kept edited)
  size_t theirs_faces = 0;  // the same for theirs
  // Box over the corners of the region's faces on all three meshes, input units.
  geometry::Box box;
  Side taken = Side::Ours;  // which side the merged mesh has here
};

// Per-face label bits (MergeLabels), for pictures of the merge (core/render/ThreeWayPicture.h).
// "Edited" means, on a base face: deleted or replaced by that side (unmatched, corners out
// of cyclic order, or attributes changed where they overlap the other side's edit: step
// 2); on a face of ours or theirs: added by that side (the same, seen from the side); on a face of the merged mesh: an added face taken from
// that side. "Moved" means the face itself is kept but a corner of it moved (by that
// side; on the merged mesh, by that side's applied edit).
inline constexpr uint8_t kFaceEditedByOurs = 1;
inline constexpr uint8_t kFaceMovedByOurs = 2;
inline constexpr uint8_t kFaceEditedByTheirs = 4;
inline constexpr uint8_t kFaceMovedByTheirs = 8;
// In a conflict's region: on base, a base face either side edited there (the faces
// MergeConflict::base_faces counts); on ours or theirs, that side's faces in the region
// (added there, or kept partners of the region's base faces: MergeConflict::ours_faces /
// theirs_faces); on the merged mesh, the region's faces as taken.
inline constexpr uint8_t kFaceInConflict = 16;

// Where a merged-mesh face comes from.
enum class FaceOrigin : uint8_t {
  Base,            // a base face no applied edit touched (corners where base has them)
  Ours,            // outside conflicts: added by ours, or a base face with a corner ours moved
  Theirs,          // the same for theirs
  ConflictOurs,    // in a conflict taken from ours: ours' added face, or a base face as ours has it
  ConflictTheirs,  // the same for theirs
};

// How far a vertex moved from its base position (input units; 0 = not moved, or new),
// by each side. On base: by that side's edit, taken or not. On ours (theirs): ours'
// (theirs') move of it, the other side's entry 0. On the merged mesh: by the applied
// edit (one side at most; an identical region counts as ours). NaN or infinite when a
// coordinate involved is not finite.
struct VertexMove {
  double ours = 0, theirs = 0;
};

// Labels of every element of the four meshes, computed from the merge's own matchings
// and regions (no second matching). Sizes: one entry per face (vertex) of base, ours,
// theirs and MergeResult::mesh. Regions both sides edited identically are labelled as
// edits of both sides on base, of each side on its own mesh, and of ours on the merged
// mesh; they carry no kFaceInConflict.
struct MergeLabels {
  std::vector<uint8_t> base_faces, ours_faces, theirs_faces, merged_faces;  // kFace* bits
  std::vector<FaceOrigin> merged_origins;                                   // per merged face
  // Per face: the number of the conflict whose region it is in (the faces that carry
  // kFaceInConflict), or 0.
  std::vector<uint32_t> base_conflicts, ours_conflicts, theirs_conflicts, merged_conflicts;
  std::vector<VertexMove> base_vertices, ours_vertices, theirs_vertices, merged_vertices;
};

// Where ours' elements are in the merged mesh, for writing it in ours' file layout
// (core/layout/AdaptLayout.h): per ours vertex (face), its merged index or kNone.
// Texcoord and normal entries and polylines keep their indices.
struct OursInMerged {
  std::vector<uint32_t> vertices, faces;
};

struct MergeResult {
  Mesh mesh;
  OursInMerged from_ours;
  std::vector<MergeConflict> conflicts;  // by number
  size_t ours_groups = 0, theirs_groups = 0;  // edit groups found on each side
  size_t identical_regions = 0;               // regions both sides edited identically
  MergeLabels labels;                         // always filled by merge_meshes
  // Whole-mesh transforms of base found on each side (step 0); empty where none.
  std::optional<geometry::Similarity> ours_transform, theirs_transform;
  bool clean() const { return conflicts.empty(); }
};

// Merges. Corner indices of all three must be valid (core::mesh_problem() is empty).
MergeResult merge_meshes(const Mesh& base, const Mesh& ours, const Mesh& theirs, const MergeOptions& options = {});

}  // namespace mvcs::core::merge
