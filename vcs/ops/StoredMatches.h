// `mvcs compare`'s matchings kept in the repository (core/crosscomp/CrossComp.h,
// MatchCache), so that a workflow that gained a commit costs one more matching, not a
// new comparison: each face map in the State table under "compare-match/" and a hash of
// the two meshes' ids, which side of the matching each is, the options it was made with
// (compare_options_text) and the format version. The value: the version, then per face of
// b a varint (0 unmatched, f + 1 for face f of a). A value that does not decode is no
// entry (the core recomputes and this replaces it).
//
// Lifetime: holds the transaction; keep() writes into it, and the caller commits it.
// Not thread-safe (the core calls it from one thread).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/crosscomp/CrossComp.h"
#include "objects/ObjectId.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {

// Everything in the options that changes a result (threads excepted), as text.
std::string compare_options_text(const core::crosscomp::CrossCompOptions& options);

class StoredMatches final : public core::crosscomp::MatchCache {
 public:
  // meshes[w][s]: the mesh object of snapshot s of workflow w.
  StoredMatches(RepoTransaction& t, std::vector<std::vector<objects::ObjectId>> meshes, std::string options_text)
      : t_(t), meshes_(std::move(meshes)), options_(std::move(options_text)) {}

  std::optional<std::vector<int32_t>> find(core::crosscomp::SnapshotRef a, core::crosscomp::SnapshotRef b,
                                           bool inter) override;
  void keep(core::crosscomp::SnapshotRef a, core::crosscomp::SnapshotRef b, bool inter,
            const std::vector<int32_t>& face_b_to_a) override;
  // Matchings read and used, and computed and written.
  size_t found() const { return found_keys_.size(); }
  size_t kept() const { return kept_; }

 private:
  std::string key(core::crosscomp::SnapshotRef a, core::crosscomp::SnapshotRef b, bool inter) const;

  RepoTransaction& t_;
  std::vector<std::vector<objects::ObjectId>> meshes_;
  std::string options_;
  std::set<std::string> found_keys_;
  size_t kept_ = 0;
};

}  // namespace mvcs::vcs
