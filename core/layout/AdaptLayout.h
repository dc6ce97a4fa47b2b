// Carrying a file's layout over to a mesh built from that file's mesh, so that the new
// file changes only where the mesh did (a merge is written in ours' layout).
//
// adapt_layout(layout, from, to, map) takes the layout of `from`'s file and returns one
// for `to`, whose elements `map` relates to `from`'s:
// - every record `to` keeps stays at its place among the file's literals (comments,
//   headers, o/g/usemtl/s statements), with its exact bytes when the record's values
//   are the same (bit for bit, indices included), else in its kind's regular form;
// - a record `to` drops leaves, and the literals around it stay;
// - a record `to` adds comes after the last record of its kind (at the end of the file
//   when `from` had none of that kind).
// OBJ's reconciliation (core/layout/ObjLayout.h) writes the face statements that added
// or moved faces need. Written with LayoutFit::Adapted, numbers `from`'s styles cannot
// spell exactly come out in their shortest form.
//
// Requirements on `map`: the kept records of each kind keep their order, and `to`'s
// records that no `from` record maps to come after the kept ones (as MeshBuilder
// builds meshes). Texcoord and normal entries and polylines keep their indices.
//
// Returns nullopt when the layout cannot be carried over, and the caller writes `to` in
// the format's canonical form: verbatim layouts, OFF and PLY files whose element counts
// (which their headers spell out) change, PLY tristrips whose faces change, and a map
// that breaks the requirements above. Pure function, thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/Mesh.h"
#include "core/layout/FileLayout.h"

namespace mvcs::core::layout {

struct RecordMap {
  std::vector<uint32_t> vertices;  // per `from` vertex: its index in `to`, or kNone
  std::vector<uint32_t> faces;     // per `from` face: its index in `to`, or kNone
};

std::optional<FileLayout> adapt_layout(const FileLayout& layout, const Mesh& from, const Mesh& to,
                                       const RecordMap& map);

}  // namespace mvcs::core::layout
