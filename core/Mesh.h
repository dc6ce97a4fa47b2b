// The stored form of a polygonal mesh: plain arrays, exactly as the file had them.
//
// Contract
// - Nothing is repaired. Non-manifold edges, repeated corner vertices, zero-area and
//   duplicate faces, faces of one or two corners and unreferenced vertices are kept.
// - Order is data: vertex, texcoord, normal, face and corner order are what the file had.
// - Coordinates are IEEE-754 doubles. A file that stores 32-bit floats (binary PLY/STL)
//   is widened bit-exactly (NaN payloads included, see core/FloatBits.h) and written
//   back as floats, so the file's bits survive a round trip.
// - Index arrays are 0-based and in range; parsers guarantee it, mesh_check() verifies it.
// - kNone (UINT32_MAX) marks an absent per-corner texcoord or normal.
// - Two meshes are the same content when every member compares equal (operator==,
//   with NaN compared by bits). objects/MeshEncoding turns exactly this into bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mvcs::core {

inline constexpr uint32_t kNone = 0xFFFFFFFFu;

enum class MeshFormat : uint8_t { Obj = 0, Ply = 1, Off = 2, Stl = 3 };

// How a PLY or STL file stores its bytes; text formats are always Ascii.
enum class Encoding : uint8_t { Ascii = 0, BinaryLittleEndian = 1, BinaryBigEndian = 2 };

// PLY scalar types, also used to say how a column is written back.
enum class ScalarType : uint8_t {
  Int8 = 0, UInt8 = 1, Int16 = 2, UInt16 = 3, Int32 = 4, UInt32 = 5, Float32 = 6, Float64 = 7
};

// One extra per-vertex or per-face property (PLY properties, OBJ vertex colours,
// OFF colours, STL facet normals and attribute words). Values are doubles, which hold
// every PLY scalar type exactly. A list column has offsets (size count+1) into values.
struct Column {
  std::string name;
  ScalarType type = ScalarType::Float64;
  bool is_list = false;
  ScalarType count_type = ScalarType::UInt8;  // only for lists
  std::vector<double> values;
  std::vector<uint32_t> offsets;  // only for lists; offsets[0] == 0

  bool operator==(const Column& o) const;
};

// The order and types of a PLY element's properties as its header declared them. The
// special names are: "x","y","z" for positions; "vertex_indices"/"vertex_index" for the
// face list. Every other property is a Column of the same name, in the same order.
struct PlyProperty {
  std::string name;
  ScalarType type = ScalarType::Float32;
  bool is_list = false;
  ScalarType count_type = ScalarType::UInt8;
  bool operator==(const PlyProperty&) const = default;
};

struct PlyLayout {
  // Element order as declared: true when "vertex" comes before "face".
  bool vertex_first = true;
  std::vector<PlyProperty> vertex_properties;
  std::vector<PlyProperty> face_properties;
  bool operator==(const PlyLayout&) const = default;
};

// An OBJ `l` statement: a polyline over vertices, with optional texcoords.
struct Polyline {
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> texcoords;  // empty, or one per vertex (kNone where absent)
  uint32_t object = kNone, group = kNone, material = kNone;  // indices into Mesh::names
  bool operator==(const Polyline&) const = default;
};

struct Mesh {
  MeshFormat format = MeshFormat::Obj;
  Encoding encoding = Encoding::Ascii;

  // --- vertices -------------------------------------------------------------------
  std::vector<double> positions;        // x,y,z per vertex
  bool positions_are_float32 = false;   // written back as 32-bit floats (PLY/STL)
  std::vector<Column> vertex_columns;   // each has one value (or list) per vertex

  // --- attribute pools (OBJ vt / vn) --------------------------------------------------
  uint8_t texcoord_dim = 2;              // 1..3 components per `vt`
  std::vector<double> texcoords;         // texcoord_dim per entry
  std::vector<double> normals;           // 3 per entry

  // --- faces --------------------------------------------------------------------------
  std::vector<uint32_t> face_offsets{0};  // size faces+1; corners of face f are
                                          // [face_offsets[f], face_offsets[f+1])
  std::vector<uint32_t> corner_vertices;  // one per corner
  std::vector<uint32_t> corner_texcoords; // empty, or one per corner (kNone if absent)
  std::vector<uint32_t> corner_normals;   // empty, or one per corner (kNone if absent)
  std::vector<Column> face_columns;       // each has one value (or list) per face

  // OBJ grouping state per face, as indices into `names` (kNone: never set). Each
  // vector is empty when the file never used the statement (or has no faces). A state
  // once set is never kNone again for later faces, and `names` holds exactly the names
  // used, in order of first use by faces and then by polylines.
  std::vector<std::string> names;         // interned in order of first use
  std::vector<uint32_t> face_objects;     // `o`
  std::vector<uint32_t> face_groups;      // `g` (all names of one statement, as written)
  std::vector<uint32_t> face_materials;   // `usemtl`
  std::vector<uint32_t> face_smoothing;   // `s`: 0 = off, else the group number

  std::vector<Polyline> polylines;        // OBJ `l`
  std::vector<std::string> material_libraries;  // OBJ `mtllib`, in order

  // --- file-level ------------------------------------------------------------------
  std::vector<std::string> comments;      // OBJ/OFF: the text after `#`; PLY: the text
                                          // after `comment `, or a whole `obj_info` line
  std::string header;                     // STL: the 80-byte binary header, or the
                                          // ASCII `solid` name; OFF: a nonzero edge
                                          // count as decimal text
  std::string off_keyword = "OFF";        // OFF: OFF, COFF, NOFF, CNOFF, ...
  PlyLayout ply;                          // PLY only

  size_t vertex_count() const { return positions.size() / 3; }
  size_t face_count() const { return face_offsets.size() - 1; }
  size_t corner_count() const { return corner_vertices.size(); }
  size_t texcoord_count() const { return texcoord_dim ? texcoords.size() / texcoord_dim : 0; }
  size_t normal_count() const { return normals.size() / 3; }
  uint32_t face_size(size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }

  bool operator==(const Mesh& o) const;

  // Takes `from`'s format, encoding, float32 flag and file-level fields (comments,
  // header, OFF keyword, PLY layout; material libraries are merged separately by callers
  // that need it), leaving every table of this mesh alone: for meshes built from others.
  void take_file_fields(const Mesh& from);
};

}  // namespace mvcs::core
