#include "vcs/Blame.h"

#include <limits>
#include <unordered_map>

#include "objects/MeshRecords.h"
#include "vcs/Error.h"
#include "vcs/MeshHistory.h"
#include "vcs/RepoTransaction.h"
#include "vcs/Revision.h"

namespace mvcs::vcs {

namespace {

struct KeyHash {
  size_t operator()(const objects::RecordKey& k) const { return size_t(k.low ^ (k.high * 0x9E3779B97F4A7C15ull)); }
};

struct Presence {
  uint32_t copies = 0;
  uint32_t origin = 0;  // history step that last took the key from zero copies
};

}  // namespace

Blame blame(Repository& repo, const std::string& path, const std::string& revision) {
  std::vector<MeshHistoryStep> steps = mesh_history(repo, path, revision);
  std::unordered_map<objects::RecordKey, Presence, KeyHash> present;
  for (size_t s = 0; s < steps.size(); ++s) {
    const MeshHistoryStep& step = steps[s];
    // A version whose every face is new shares nothing with what came before (this is
    // also how a path that was deleted and made again starts over).
    if (step.added.size() == step.faces) present.clear();
    for (const auto& k : step.deleted.keys) {
      auto it = present.find(k);
      if (it != present.end() && --it->second.copies == 0) present.erase(it);
    }
    for (const auto& k : step.added.keys) {
      Presence& p = present[k];
      if (p.copies++ == 0) p.origin = uint32_t(s);
    }
  }

  Blame b;
  b.path = path;
  b.history_steps = steps.size();
  RepoTransaction t(repo, false);
  b.revision = resolve_commit(t.store, t.refs, revision);  // REV itself, which may not change the path
  b.mesh = t.chain.load(steps.back().delta);
  const core::Mesh& m = *b.mesh;
  std::vector<objects::RecordKey> keys = objects::face_keys(m);
  std::vector<int64_t> commit_of_step(steps.size(), -1);
  std::vector<uint32_t> owner(keys.size());
  for (size_t f = 0; f < keys.size(); ++f) {
    auto it = present.find(keys[f]);
    if (it == present.end())
      throw Error(ErrorCode::MissingObject, "the stored deltas of '" + path + "' do not add up to its version at " +
                                                revision + " (run mvcs fsck)");
    owner[f] = it->second.origin;
    commit_of_step[owner[f]] = 0;
  }
  for (size_t s = 0; s < steps.size(); ++s) {
    if (commit_of_step[s] < 0) continue;
    commit_of_step[s] = int64_t(b.commits.size());
    BlameCommit c;
    c.id = steps[s].commit;
    c.commit = t.store.commit(c.id);
    c.step = s;
    c.min = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
    c.max = {-c.min[0], -c.min[1], -c.min[2]};
    b.commits.push_back(std::move(c));
  }
  b.face_commit.resize(keys.size());
  for (size_t f = 0; f < keys.size(); ++f) {
    uint32_t ci = uint32_t(commit_of_step[owner[f]]);
    b.face_commit[f] = ci;
    BlameCommit& c = b.commits[ci];
    ++c.faces;
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      const double* p = &m.positions[3 * size_t(m.corner_vertices[k])];
      for (int a = 0; a < 3; ++a) {
        c.min[a] = std::min(c.min[a], p[a]);
        c.max[a] = std::max(c.max[a], p[a]);
      }
    }
  }
  return b;
}

}  // namespace mvcs::vcs
