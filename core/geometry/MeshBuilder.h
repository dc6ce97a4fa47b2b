// Assembles a core::Mesh from a start mesh and faces of other meshes: the one way the
// cores and the repository build a mesh out of meshes (merge output, revert, close-ups,
// summary steps).
//
// Model
// - The builder starts from a copy of `start`: its file-level fields (format, encoding,
//   comments, header, PLY layout), material libraries, vertex and face column schemas,
//   texcoord and normal pools, vertices, faces and polylines, in their order.
// - Vertices have builder ids: the start's 0 .. n-1, then added ones in order of adding.
//   Faces of the result are the start's faces not removed, in start order (a replaced
//   face stays at its place), then the added faces in order of adding.
// - A face from another mesh carries its per-corner texcoords and normals (their values
//   copied into the result's pools once per source entry, never the whole pool; padded
//   with 0 or cut to the result's texcoord dimension; an entry whose value the result's
//   pool already holds, bit for bit, reuses that entry), its face column values, and its
//   object, group, material (by name) and smoothing group. A vertex from another mesh
//   carries its position and column values. Columns are the start's: a source's column
//   of the same name and shape (list or not) gives the values, 0 or an empty list where
//   it has none; columns only a source has are not added.
// - Vertices keep their order; finish() compacts only as asked (Compaction).
//
// The result keeps the invariants of core/Mesh.h in the form the readers return them,
// so that writing and reading it gives it back: `names` holds exactly the names used, in
// order of first use by faces and then polylines; a per-face state (o, g, usemtl, s) is
// present when the start or the source of some result face has it, is kNone only before
// its first set value (a face without one takes the state before it, as a reader would),
// and is empty without faces; per-corner texcoord and normal arrays are empty when no
// corner has one; texcoord_dim is the start's, or the first copied source's when the
// start has no texcoords.
//
// Lifetime: `start` and every source mesh must outlive the builder. Not thread-safe.
// Errors: indices out of range are the caller's bug (not checked beyond asserts).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/Mesh.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::geometry {

// Which values a replaced face keeps from the start face it replaces (the rest, and
// always its corner order and vertices, come from the source face).
struct KeptValues {
  bool texcoords = false, normals = false;  // per corner: the start corner on the same vertex
  bool columns = false;                     // face column values
  bool states = false;                      // object, group, material, smoothing
};

class MeshBuilder {
 public:
  explicit MeshBuilder(const Mesh& start);

  // --- vertices -------------------------------------------------------------------
  // A new vertex with `src`'s vertex w (position and column values); returns its id.
  uint32_t add_vertex(const Mesh& src, uint32_t w);
  // A new vertex at p (columns 0 or empty); returns its id.
  uint32_t add_vertex(const Vec3& p);
  // Start vertex v takes `src`'s vertex w's position and the values of the columns `src`
  // has; the columns it lacks keep v's values.
  void set_vertex(uint32_t v, const Mesh& src, uint32_t w);
  // Start vertex v goes even if the start's faces never used it (Compaction::Unused);
  // a vertex the result still uses stays whatever this says.
  void remove_vertex(uint32_t v);
  size_t vertex_count() const { return start_.vertex_count() + added_.size(); }

  // --- faces ----------------------------------------------------------------------
  // Start face f is left out.
  void remove_face(uint32_t f);
  // Start face f becomes face g of `src`, in f's place, on builder vertices `corners`,
  // keeping the start face's values `keep` names. A corner whose vertex the start face
  // does not have takes `src`'s values.
  void replace_face(uint32_t f, const Mesh& src, uint32_t g, std::span<const uint32_t> corners,
                    KeptValues keep = {});
  // Appends face g of `src` on builder vertices `corners` (one per corner of g).
  void add_face(const Mesh& src, uint32_t g, std::span<const uint32_t> corners);
  // Appends a face with these corners and no attributes.
  void add_face(std::span<const uint32_t> corners);

  // Appends `src`'s material libraries the start does not name yet.
  void add_material_libraries(const Mesh& src);

  enum class Compaction {
    None,      // every vertex stays
    Unused,    // drops the vertices no result face or polyline uses, except start vertices
               // no start face used either (kept unreferenced on purpose) unless
               // remove_vertex() named them; order kept
    FirstUse,  // drops every unused vertex and numbers the rest in order of first use by
               // faces, then polylines (as STL files number them)
  };
  // The result. The builder is spent afterwards, but for result_vertex().
  Mesh finish(Compaction compaction = Compaction::None);
  // After finish(): the result index of builder vertex v, or kNone when it was dropped.
  uint32_t result_vertex(uint32_t v) const { return result_id_[v]; }
  // After finish(): the result index of start face f (a replaced face included), or kNone
  // when it was removed.
  uint32_t result_face(uint32_t f) const { return result_face_[f]; }

 private:
  static constexpr uint32_t kStart = 0;       // source index of the start mesh
  static constexpr uint32_t kBare = kNone;    // a face or vertex without a source
  static constexpr uint32_t kRemoved = kNone - 1;

  // Where a vertex's values come from: a source's vertex, or a bare position.
  struct VertexFrom {
    uint32_t source;  // index into sources_, or kBare
    uint32_t vertex;  // in the source
    Vec3 position;
  };
  // A face of the result: its source face and its corners (builder vertex ids).
  struct FaceFrom {
    uint32_t source;  // index into sources_, or kBare
    uint32_t face;    // in the source
    uint32_t first, count;  // its corners: in corners_, or for a kept start face in the start's
    bool kept_start = false;  // a start face as it was
    uint32_t start_face = kNone;  // replacing this start face, whose values `keep` names
    KeptValues keep;
  };
  // A source mesh with its columns matched to the start's, and its pool entries' indices
  // in the result once copied.
  struct Source {
    const Mesh* mesh;
    std::vector<const Column*> vertex_columns, face_columns;  // per start column, or nullptr
    std::vector<uint32_t> texcoord_ids, normal_ids;           // per source entry, or kNone
  };

  uint32_t source_of(const Mesh& m);
  FaceFrom face_from(uint32_t source, uint32_t g, std::span<const uint32_t> corners);
  std::vector<FaceFrom> result_faces() const;
  const uint32_t* corners_of(const FaceFrom& f) const;
  void number_vertices(Compaction compaction, const std::vector<FaceFrom>& faces);
  void write_vertices(Mesh& out) const;
  void write_corners(Mesh& out, const std::vector<FaceFrom>& faces);
  void write_face_columns(Mesh& out, const std::vector<FaceFrom>& faces) const;
  void write_states(Mesh& out, const std::vector<FaceFrom>& faces) const;
  uint32_t pooled(Source& s, bool texcoord, uint32_t index, Mesh& out);
  // The start's corner of face `start_face` on builder vertex v, or kNone.
  uint32_t start_corner(uint32_t start_face, uint32_t v) const;
  uint32_t pool_entry(bool texcoord, const double* values, Mesh& out);

  const Mesh& start_;
  std::vector<Source> sources_;
  std::unordered_map<const Mesh*, uint32_t> source_index_;
  std::vector<VertexFrom> added_;      // vertices after the start's
  std::vector<VertexFrom> moved_;      // new values of start vertices
  std::vector<uint32_t> moved_index_;  // per start vertex: index into moved_, or kNone
  std::vector<uint8_t> removed_vertex_;
  std::vector<uint32_t> start_face_;   // per start face: kNone (kept), kRemoved, or index into faces_
  std::vector<FaceFrom> faces_;        // replacements and added faces, in order
  std::vector<uint32_t> appended_;     // indices into faces_ of the added ones, in order
  std::vector<uint32_t> corners_;      // corners of faces_
  std::vector<std::string> libraries_;
  std::vector<uint32_t> result_id_;    // per builder vertex, after finish()
  std::vector<uint32_t> result_face_;  // per start face, after finish()
  // Per pool (texcoords, normals): the result's entries by the bytes of their values.
  std::unordered_map<std::string, uint32_t> pool_index_[2];
};

}  // namespace mvcs::core::geometry
