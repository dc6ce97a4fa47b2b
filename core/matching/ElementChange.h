// The one mesh-level notion of "this element changed": for a matched pair of vertices or
// faces of two meshes, which of their values differ. Diff (MeshDiff), merge (MeshMerge's
// edits and its identical-outcome test) and through them the three-way picture and the
// JSON all classify with it.
//
// Contract
// - Values are compared by value, never by index or bits: two doubles are the same when
//   they compare equal (so -0 and 0 are the same: files write either for a point on a
//   plane) or have identical bits (NaN payloads, as core/Mesh.h stores them); texcoords
//   and normals through their pools (pools differ between files); object, group and
//   material by name; a face without a smoothing group is smoothing off (0).
// - Columns (PLY properties, OBJ vertex colours, OFF colours, STL attributes) are paired
//   by name and shape (list or not), whatever their scalar type. Only columns both meshes
//   have are compared: a column one mesh lacks is a change of the file's schema, which
//   `status` reports by the file, not a change of each element.
// - Colour columns (red, green, blue, alpha, r, g, b, a, color, diffuse_red, ...) are
//   told apart from other columns.
// - AttributeTolerance (default: none, exact) lets normals and texcoords differ a little
//   and still be the same: per corner through the pools, and in vertex columns named as
//   normals (nx, ny, nz, normal_x, ...) or texcoords (u, v, s, t, texture_u, ...). A
//   component is the same when |a - b| <= the tolerance (absolute, per component, in the
//   attribute's own units) or by value as above. Positions and all other values stay
//   exact. Merge (MergeOptions) and the diff's region count use a tolerance, so that an
//   exporter's rounding of normals is no edit there; status and identity never do.
// - Face comparisons pair corner k of face fa with corner (k + rotation) % n of face fb;
//   the faces must have the same number of corners n (callers match corners first).
// This is not file identity: `status` and the object store go by bytes and records
// (objects/MeshRecords), where any change of a file is a change.
//
// Lifetime: both meshes must outlive the ElementChange. Thread-safe for concurrent const
// calls. Indices out of range are the caller's bug.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/Mesh.h"

namespace mvcs::core::matching {

// The same value: equal, or the same bits.
bool same_value(double a, double b);
// The same value, or finite and at most `tolerance` apart (tolerance >= 0).
bool same_value(double a, double b, double tolerance);

// How far normals and texcoords may differ and still be the same (absolute, per
// component). 0: exact, by value.
struct AttributeTolerance {
  double normal = 0;
  double texcoord = 0;
};

struct VertexChange {
  bool position = false;
  bool colour = false;   // a colour column
  bool columns = false;  // another column (PLY normals, custom properties, ...)
  bool attributes() const { return colour || columns; }
  bool any() const { return position || attributes(); }
};

struct FaceChange {
  bool texcoords = false, normals = false;  // per corner
  bool colour = false, columns = false;     // face columns, as for vertices
  bool object = false, group = false, material = false, smoothing = false;
  bool any() const {
    return texcoords || normals || colour || columns || object || group || material || smoothing;
  }
};

class ElementChange {
 public:
  ElementChange(const Mesh& a, const Mesh& b, AttributeTolerance tolerance = {});

  // What differs between vertex va of a and vertex vb of b.
  VertexChange vertex(uint32_t va, uint32_t vb) const;
  // What differs between face fa of a and face fb of b, corners paired by `rotation`.
  FaceChange face(uint32_t fa, uint32_t fb, uint32_t rotation) const;

 private:
  struct ColumnPair {
    const Column* a;
    const Column* b;
    bool colour;
    double tolerance;  // the normal or texcoord tolerance for such a column, else 0
  };
  static std::vector<ColumnPair> pair_columns(const std::vector<Column>& a, const std::vector<Column>& b,
                                              AttributeTolerance tolerance);

  const Mesh& a_;
  const Mesh& b_;
  AttributeTolerance tolerance_;
  std::vector<ColumnPair> vertex_columns_, face_columns_;
};

}  // namespace mvcs::core::matching
