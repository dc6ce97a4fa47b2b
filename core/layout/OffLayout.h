// The layout of an OFF file (core/layout/FileLayout.h): the keyword, comments and counts
// as literals, then one line per vertex and per face.
//
// Records: kOffVertex and kOffFace lines (an element spread over several lines, or
// several on one line, makes the file verbatim). Styles: positions, vertex columns,
// face colours. Texts: the vertex lines' and the face lines' trailing blanks.
#pragma once

#include <string>
#include <string_view>

#include "core/ByteSink.h"
#include "core/Mesh.h"
#include "core/layout/FileLayout.h"

namespace mvcs::core::layout {

inline constexpr uint8_t kOffVertex = 0, kOffFace = 1;

// The layout of `bytes`, which read_off() parsed into `mesh`. Not verified: see
// core/MeshFile.h's extract_layout().
// `styles`, when given, replaces the styles the extractor would detect.
FileLayout extract_off_layout(std::string_view bytes, const Mesh& mesh,
                              const std::vector<NumberStyle>* styles = nullptr);

// `mesh` written as `layout` says; with a sink, handed to it as it is made (the
// result is then empty). Throws std::invalid_argument as write_off() does.
std::string write_off(const Mesh& mesh, const FileLayout& layout, LayoutFit fit = LayoutFit::Adapted,
                      const ByteSink* sink = nullptr);

}  // namespace mvcs::core::layout
