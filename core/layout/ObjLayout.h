// The layout of an OBJ file (core/layout/FileLayout.h).
//
// Records: element kinds kVertex (`v` lines), kTexcoord (`vt`), kNormal (`vn`), kFace
// (`f`) and kPolyline (`l`), one physical line each (a continued line is one record);
// every other line (comments, blank lines, o / g / usemtl / s / mtllib) is literal.
// Streams of styles: positions, vertex columns, texcoords, normals.
//
// Writing with a layout reconciles face state: before a face or polyline, the
// statements the mesh needs and the layout's literals have not set (o, g, usemtl, s)
// are written, so a mesh built from another one's layout (a merge) reads back as
// itself. A layout extracted from a file never needs one.
#pragma once

#include <string>
#include <string_view>

#include "core/ByteSink.h"
#include "core/Mesh.h"
#include "core/layout/FileLayout.h"

namespace mvcs::core::layout {

inline constexpr uint8_t kObjVertex = 0, kObjTexcoord = 1, kObjNormal = 2, kObjFace = 3, kObjPolyline = 4;
inline constexpr size_t kObjStreams = 4;  // positions, vertex columns, texcoords, normals

// The layout of `bytes`, which read_obj() parsed into `mesh`. Not verified: see
// core/MeshFile.h's extract_layout().
// `styles`, when given, replaces the styles the extractor would detect.
FileLayout extract_obj_layout(std::string_view bytes, const Mesh& mesh,
                              const std::vector<NumberStyle>* styles = nullptr);

// `mesh` written as `layout` says; with a sink, handed to it as it is made (the
// result is then empty). Throws std::invalid_argument for meshes OBJ cannot
// hold, as write_obj() does.
std::string write_obj(const Mesh& mesh, const FileLayout& layout, LayoutFit fit = LayoutFit::Adapted,
                      const ByteSink* sink = nullptr);

}  // namespace mvcs::core::layout
