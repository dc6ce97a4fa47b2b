// Rebuilding a version from a base mesh and the chain of deltas that leads to it, in one
// pass (docs/format.md, "Keyframes").
//
// Applying deltas one at a time copies the whole mesh once per delta. apply_chain()
// instead describes each table of the result as pieces of its sources (the base mesh,
// or one delta's new records) by composing the deltas' run lists pairwise, pulls the
// index maps back along the chain as stretches of records (arrays only where faces are
// translated: a delta's new faces, and the base's), and writes the result once. Its cost
// is about the result plus, per delta, its runs and its new records
// (vcs::chain_step_work() counts it), so a long chain of small edits to a dense mesh
// rebuilds at about the cost of the mesh.
//
// The result equals applying the deltas one at a time with apply_delta(). Every delta
// is checked against the table sizes and schema of the version below it; a chain that
// does not fit raises CorruptObject. Only the result is checked with
// core::mesh_problem(): an intermediate version is checked when it is rebuilt itself.
// Pure function; the caller owns the base and the deltas, which are not kept.
#pragma once

#include <cstdint>
#include <span>

#include "core/Mesh.h"
#include "objects/MeshDelta.h"

namespace mvcs::objects {

// The version `deltas` (oldest first, each based on the one before it, the first on
// `base`; nullptr: the empty mesh) lead to. An empty chain gives a copy of the base.
core::Mesh apply_chain(const core::Mesh* base, std::span<const MeshDelta* const> deltas);

}  // namespace mvcs::objects
