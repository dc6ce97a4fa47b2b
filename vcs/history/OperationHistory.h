// The recorded operations of a mesh path (objects::Commit::operations, as
// `import-sequence` stores them) with the mesh state after each, for MeshFlow.
//
// The chain is the first-parent history of `revision`, oldest first, from the first
// commit that has `path`. A commit carrying operations o1..ok that changed the path's
// content leaves o1..o(k-1) at the previous content and ok at the new one; a commit that
// did not change it leaves all at the current content. States are numbered by content.
#pragma once

#include <string>
#include <vector>

#include "core/meshflow/Clusters.h"
#include "objects/Commit.h"
#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct OperationHistory {
  std::vector<objects::ObjectId> commits;  // commits carrying operations, oldest first
  std::vector<objects::Operation> recorded;     // every operation, in order
  std::vector<core::meshflow::Operation> ops;   // the same, with states
  std::vector<uint32_t> commit_of;              // per operation, index into commits
};

// Raises Error(BadRevision), or Error(NotFound) when `path` is in no commit of the chain.
OperationHistory operation_history(Repository& repo, const std::string& path, const std::string& revision = "HEAD");

}  // namespace mvcs::vcs
