// Element equality by bits, as Mesh::operator== compares whole meshes (NaN equals itself,
// -0.0 differs from 0.0): for checks that two elements would be written or encoded
// identically (core/layout/AdaptLayout, objects/MeshRecords). Value equality with
// tolerances, "this element changed", is core/matching/ElementChange.h's.
#pragma once

#include <cstddef>
#include <vector>

#include "core/Mesh.h"

namespace mvcs::core {

bool same_bits(const double* a, const double* b, size_t n);
// Element i of columns `a` and element j of columns `b` have the same values (the same
// number of columns, list or not alike).
bool same_column_values(const std::vector<Column>& a, size_t i, const std::vector<Column>& b, size_t j);
// Vertex va of a and vb of b: the same position and vertex column values.
bool same_vertex_values(const Mesh& a, size_t va, const Mesh& b, size_t vb);

}  // namespace mvcs::core
