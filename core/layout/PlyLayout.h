// The layout of a PLY file (core/layout/FileLayout.h): its header as a literal, then the
// rows of its elements in file order, written again by core/PlyWriter.h.
//
// Records: kind kPlyVertex (a vertex row) and kPlyFace (a face row, or a tristrips row
// when FileLayout::strips holds the file's strips: core/PlyWriter.h's Strips). ASCII
// rows are lines, each float property spelled in its own style (styles: the vertex
// properties in header order, then the face properties); blank lines between rows are
// literal. Binary rows are their bytes, which the mesh determines exactly.
#pragma once

#include <string>
#include <string_view>

#include "core/ByteSink.h"
#include "core/Mesh.h"
#include "core/layout/FileLayout.h"

namespace mvcs::core::layout {

inline constexpr uint8_t kPlyVertex = 0, kPlyFace = 1;

// The layout of `bytes`, which read_ply() parsed into `mesh`. Not verified: see
// core/MeshFile.h's extract_layout().
// `styles`, when given, replaces the styles the extractor would detect.
FileLayout extract_ply_layout(std::string_view bytes, const Mesh& mesh,
                              const std::vector<NumberStyle>* styles = nullptr);

// `mesh` written as `layout` says; with a sink, handed to it as it is made (the
// result is then empty). Throws std::invalid_argument as write_ply() does.
std::string write_ply(const Mesh& mesh, const FileLayout& layout, LayoutFit fit = LayoutFit::Adapted,
                      const ByteSink* sink = nullptr);

}  // namespace mvcs::core::layout
