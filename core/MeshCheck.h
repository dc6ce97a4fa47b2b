// Structural validity of a Mesh: every index in range, every array of the size its
// counts demand. Parsers produce only valid meshes; decoders and fsck use this to reject
// stored bytes that would otherwise make a mesh unsafe to use.
#pragma once

#include <string>

#include "core/Mesh.h"

namespace mvcs::core {

// "" when `mesh` is valid, else a description of the first problem found.
std::string mesh_problem(const Mesh& mesh);

}  // namespace mvcs::core
