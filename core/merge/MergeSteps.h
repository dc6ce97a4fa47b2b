// The merge's steps as core/merge/MeshMerge.cpp and MergeLabels.cpp share them: one
// side's edits, the regions they form, which side each region takes, and where the
// merged mesh's elements come from. Internal to core/merge: nothing outside includes it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/Mesh.h"
#include "core/UnionFind.h"
#include "core/distance/MeshGraph.h"
#include "core/matching/MeshMatching.h"
#include "core/merge/MeshMerge.h"

namespace mvcs::core::merge::detail {

using matching::Matching;

// Steps 1-5 of MeshMerge.h on the graphs of three meshes in one frame (no alignment):
// merge_meshes after it has brought them into one (MergeAcrossTransforms.cpp).
MergeResult merge_in_one_frame(const distance::MeshGraph& base, const distance::MeshGraph& ours,
                               const distance::MeshGraph& theirs, const MergeOptions& options);

// One side's edits of base, grouped.
struct SideEdits {
  const Mesh* side = nullptr;
  Matching match;  // the matching as the merge uses it (see find_edits)
  std::vector<uint8_t> face_deleted;   // per base face
  std::vector<uint8_t> face_edited;    // per base face: deleted or with a moved corner
  std::vector<uint8_t> face_added;     // per side face
  std::vector<int32_t> vertex_group;   // per base vertex: the group using it, or -1
  std::vector<uint8_t> vertex_changed; // per base vertex: moved or deleted
  std::vector<int32_t> base_face_group;  // per edited base face
  std::vector<int32_t> side_face_group;  // per added side face
  std::vector<int32_t> side_vertex_group;  // per unmatched side vertex
  std::vector<uint8_t> face_attributes;    // per base face: kept, with changed values
  // Per base vertex: the side vertex the matcher paired it with where the merge takes the
  // pair as a deletion and an addition (see find_edits), else kUnmatched.
  std::vector<int32_t> unpaired;
  size_t groups = 0;
};

// Step 4's regions: groups of both sides joined when they edit the same base face, or
// where one side moves or deletes a vertex the other uses. Merely sharing an unchanged
// vertex (a pole both edits' faces reach) is no conflict: both edits keep it where it is.
// One node per group, ours' first; a region is named by its root node.
class Regions {
 public:
  Regions(const SideEdits (&edits)[2], uint32_t nbv, uint32_t nbf)
      : edits_(edits), n_o_(uint32_t(edits[0].groups)), uf_(edits[0].groups + edits[1].groups) {
    for (uint32_t v = 0; v < nbv; ++v)
      if (edits[0].vertex_group[v] >= 0 && edits[1].vertex_group[v] >= 0 &&
          (edits[0].vertex_changed[v] || edits[1].vertex_changed[v]))
        uf_.unite(uint32_t(edits[0].vertex_group[v]), n_o_ + uint32_t(edits[1].vertex_group[v]));
    for (uint32_t f = 0; f < nbf; ++f)
      if (edits[0].base_face_group[f] >= 0 && edits[1].base_face_group[f] >= 0)
        uf_.unite(uint32_t(edits[0].base_face_group[f]), n_o_ + uint32_t(edits[1].base_face_group[f]));
    for (int s = 0; s < 2; ++s) {
      has_side_[s].assign(size(), 0);
      for (uint32_t g = 0; g < edits[s].groups; ++g) has_side_[s][of(s, int32_t(g))] = 1;
    }
  }
  size_t size() const { return edits_[0].groups + edits_[1].groups; }
  uint32_t of(int side, int32_t group) { return uf_.find(side == 0 ? uint32_t(group) : n_o_ + uint32_t(group)); }
  // The region of a base face either side edited, or -1.
  int64_t of_base_face(uint32_t f) {
    for (int s = 0; s < 2; ++s)
      if (edits_[s].base_face_group[f] >= 0) return of(s, edits_[s].base_face_group[f]);
    return -1;
  }
  bool is_root(uint32_t r) { return uf_.find(r) == r; }
  bool has(int side, uint32_t r) const { return has_side_[side][r] != 0; }
  bool mixed(uint32_t r) const { return has(0, r) && has(1, r); }

 private:
  const SideEdits (&edits_)[2];
  uint32_t n_o_;
  UnionFind uf_;
  std::vector<uint8_t> has_side_[2];
};

// Which side each region takes (-1 for non-root nodes) and, for conflicts, the index of
// its MergeConflict.
struct RegionChoice {
  std::vector<int8_t> side;
  std::vector<int32_t> conflict_of;
  // Whether `group` of side s is applied.
  bool applied(Regions& regions, int s, int32_t group) const {
    return group >= 0 && side[regions.of(s, group)] == s;
  }
  bool conflicted(int64_t r) const { return r >= 0 && conflict_of[r] >= 0; }
  // The number of region r's conflict, or 0.
  uint32_t number(int64_t r) const { return conflicted(r) ? uint32_t(conflict_of[r] + 1) : 0; }
};

// Where the merged mesh's elements come from, for its labels.
struct MergedSources {
  struct Face {
    uint32_t face;
    int side;  // -1: base
  };
  std::vector<Face> faces;                               // per merged face
  std::vector<std::pair<int8_t, int32_t>> vertex_source;  // per base vertex: (side, its vertex) in applied edits
  std::vector<uint32_t> merged_vertex;                   // per base vertex: in the merged mesh, or kNone
};

// Labels of base's, ours' and theirs' faces and vertices (MergeLabels), from the edits,
// regions and choices.
void label_inputs(const Mesh& base, const SideEdits (&edits)[2], Regions& regions, const RegionChoice& choice,
                  MergeLabels& labels);
// Labels of the merged mesh's faces and vertices.
void label_merged(const Mesh& base, const SideEdits (&edits)[2], Regions& regions, const RegionChoice& choice,
                  const MergedSources& src, size_t merged_vertices, MergeLabels& labels);

}  // namespace mvcs::core::merge::detail
