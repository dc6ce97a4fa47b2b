// How `mvcs diff` prints a mesh diff: the one-line summary and the --json form
// (docs/json.md, "diff").
#pragma once

#include <string>

#include "commands/JsonWriter.h"
#include "core/matching/MeshDiff.h"

namespace mvcs::commands {

// How a transform of the alignment reads: "turned 90° about x, scaled ×0.01",
// "mirrored in x", "moved by (1, 0, 0)".
std::string transform_reading(const core::geometry::Similarity& s);

// "whole mesh turned 90° about x", "1 part (6 vertices) moved by (0, 1, 0)": the
// alignment as the summary below states it.
std::string transform_summary(const core::matching::Alignment& alignment);

// `s` with the degree and times signs spelled for an ASCII-only font ("deg", "x").
std::string ascii(std::string s);

// "ship.obj: whole mesh turned 90° about x; then +212 faces, -180 faces, 96 vertices moved (max 0.31), 5 vertices with new
// attributes, 14 faces with new attributes, 3 regions", or "ship.obj: unchanged" (after a
// transform: "...; otherwise unchanged").
std::string mesh_diff_summary(const std::string& path, const core::matching::MeshDiff& d);

// The schema's fields (a, b, vertex_matches, ..., cost), written into the open object.
void write_mesh_diff_fields(JsonWriter& w, const core::matching::MeshDiff& d);

}  // namespace mvcs::commands
