// The layout of an ASCII STL file (core/layout/FileLayout.h): the "solid" and
// "endsolid" lines and anything between facets as literals, each facet block one record.
// A binary STL is written exactly from the mesh and has the empty layout.
//
// Records: kStlFacet, from its "facet" line through its "endfacet" line. Styles: facet
// normals, positions. Texts: the indentation of the facet, outer loop, vertex, endloop
// and endfacet lines.
#pragma once

#include <string>
#include <string_view>

#include "core/ByteSink.h"
#include "core/Mesh.h"
#include "core/layout/FileLayout.h"

namespace mvcs::core::layout {

inline constexpr uint8_t kStlFacet = 0;

// The layout of `bytes`, which read_stl() parsed into `mesh`. Not verified: see
// core/MeshFile.h's extract_layout().
// `styles`, when given, replaces the styles the extractor would detect.
FileLayout extract_stl_layout(std::string_view bytes, const Mesh& mesh,
                              const std::vector<NumberStyle>* styles = nullptr);

// `mesh` written as `layout` says; with a sink, handed to it as it is made (the
// result is then empty). Throws std::invalid_argument as write_stl() does.
std::string write_stl(const Mesh& mesh, const FileLayout& layout, LayoutFit fit = LayoutFit::Adapted,
                      const ByteSink* sink = nullptr);

}  // namespace mvcs::core::layout
