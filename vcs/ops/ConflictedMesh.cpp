#include "vcs/ops/ConflictedMesh.h"

#include "core/MeshFile.h"
#include "core/merge/ConflictSides.h"
#include "core/merge/MergedFile.h"
#include "vcs/store/MergeState.h"

namespace mvcs::vcs {

ConflictedFiles conflicted_files(MeshChain& chain, const core::merge::MergeResult& merged, const std::string& path,
                                 const objects::ObjectId& ours_delta, const core::Mesh& ours,
                                 const core::Mesh& theirs, const std::vector<bool>& pending) {
  const core::layout::FileLayout layout = chain.layout(ours_delta);
  ConflictedFiles out;
  if (merged.mesh.format == core::MeshFormat::Obj) {
    core::merge::BothSides both = core::merge::with_both_sides(merged, ours, theirs, pending);
    out.work = core::merge::merged_file(both.mesh, both.from_ours, ours, layout).bytes;
    return out;
  }
  out.work = core::merge::merged_file(merged.mesh, merged.from_ours, ours, layout).bytes;
  for (const auto& c : merged.conflicts)
    if (c.number <= pending.size() && pending[c.number - 1])
      out.sides.emplace_back(conflict_file_path(path, c.number),
                             core::write_mesh(core::merge::conflict_region(merged, theirs, core::merge::Side::Theirs, c.number)));
  return out;
}

}  // namespace mvcs::vcs
