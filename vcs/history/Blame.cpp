#include "vcs/history/Blame.h"

#include <unordered_map>

#include "objects/MeshDelta.h"
#include "objects/MeshRecords.h"
#include "vcs/store/FlatTree.h"
#include "vcs/history/RenameDetection.h"
#include "vcs/base/Error.h"
#include "vcs/history/MeshHistory.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {

namespace {

struct KeyHash {
  size_t operator()(const objects::RecordKey& k) const { return size_t(k.low ^ (k.high * 0x9E3779B97F4A7C15ull)); }
};

struct Presence {
  uint32_t copies = 0;
  uint32_t origin = 0;  // history step that last took the key from zero copies
};

// The presence of each key, and the commits of the walked history, oldest first.
struct Walk {
  std::unordered_map<objects::RecordKey, Presence, KeyHash> present;
  std::vector<objects::ObjectId> commits;  // per history step
  std::vector<MeshHistoryStep> last_steps;  // the blamed path's own steps
};

std::vector<objects::RecordKey> keys_of(const core::Mesh& m, const std::vector<uint32_t>& faces) {
  std::vector<objects::RecordKey> all = objects::face_keys(m), out;
  for (uint32_t f : faces) out.push_back(all[f]);
  return out;
}

void apply(Walk& w, uint32_t step, const std::vector<objects::RecordKey>& deleted,
           const std::vector<objects::RecordKey>& added, bool fresh) {
  // A version whose every face is new shares nothing with what came before (this is also
  // how a path that was deleted and made again starts over).
  if (fresh) w.present.clear();
  for (const auto& k : deleted) {
    auto it = w.present.find(k);
    if (it != w.present.end() && --it->second.copies == 0) w.present.erase(it);
  }
  for (const auto& k : added) {
    Presence& p = w.present[k];
    if (p.copies++ == 0) p.origin = step;
  }
}

void walk(Repository& repo, const std::string& path, const std::string& revision, Walk& w, int depth);

// A merge commit's stored delta is against its first parent, so the faces it brings from
// the other parents look new. Those a later parent's version of the path has keep the
// origin that parent's own history gives them (the commit that made them there).
void credit_other_parents(Repository& repo, const std::string& path, const MeshHistoryStep& step, uint32_t index,
                          Walk& w, int depth) {
  std::vector<objects::ObjectId> parents;
  {
    RepoTransaction t(repo, false);
    parents = t.store.commit(step.commit).parents;
  }
  for (size_t p = 1; p < parents.size(); ++p) {
    {
      RepoTransaction t(repo, false);
      FlatTree files = read_commit_files(t.store, parents[p]);
      auto it = files.find(path);
      if (it == files.end() || it->second.kind != objects::EntryKind::Mesh) continue;
    }
    Walk side;
    walk(repo, path, parents[p].hex(), side, depth + 1);
    std::unordered_map<objects::ObjectId, uint32_t, objects::ObjectIdHash> known;
    for (uint32_t i = 0; i < w.commits.size(); ++i) known.emplace(w.commits[i], i);
    for (const auto& k : step.added.keys) {
      auto mine = w.present.find(k);
      auto theirs = side.present.find(k);
      if (mine == w.present.end() || mine->second.origin != index || theirs == side.present.end()) continue;
      const objects::ObjectId& origin = side.commits[theirs->second.origin];
      auto [it, fresh] = known.emplace(origin, uint32_t(w.commits.size()));
      if (fresh) w.commits.push_back(origin);
      mine->second.origin = it->second;
    }
  }
}

// Walks `path`'s history up to `revision`; when its first version was a rename of
// another mesh (vcs/history/RenameDetection.h), that mesh's history first, then the step between
// the two versions computed from the meshes.
void walk(Repository& repo, const std::string& path, const std::string& revision, Walk& w, int depth) {
  std::vector<MeshHistoryStep> steps = mesh_history(repo, path, revision);
  std::shared_ptr<const core::Mesh> renamed_from;
  if (depth < 32) {
    std::optional<std::string> source;
    std::optional<objects::ObjectId> parent_commit;
    {
      RepoTransaction t(repo, false);
      objects::Commit c = t.store.commit(steps[0].commit);
      if (!c.parents.empty()) {
        FlatTree before = read_commit_files(t.store, c.parents[0]);
        source = rename_source(t.chain, before, read_flat_tree(t.store, c.tree), path);
        if (source && before.at(*source).kind == objects::EntryKind::Mesh) {
          parent_commit = c.parents[0];
          renamed_from = t.chain.load(before.at(*source).id);
        }
      }
    }
    if (renamed_from) walk(repo, *source, parent_commit->hex(), w, depth + 1);
  }
  RepoTransaction t(repo, false);
  for (size_t s = 0; s < steps.size(); ++s) {
    const MeshHistoryStep& step = steps[s];
    uint32_t index = uint32_t(w.commits.size());
    w.commits.push_back(step.commit);
    if (s == 0 && renamed_from) {
      auto mesh = t.chain.load(step.delta);
      objects::MeshDelta d = objects::compute_delta(renamed_from.get(), *mesh, std::nullopt, 0);
      apply(w, index, keys_of(*renamed_from, objects::deleted_faces(d)), keys_of(*mesh, objects::added_faces(d)),
            d.faces_added == mesh->face_count());
    } else {
      apply(w, index, step.deleted.keys, step.added.keys, step.added.size() == step.faces);
      if (depth < 32) credit_other_parents(repo, path, step, index, w, depth);
    }
  }
  w.last_steps = std::move(steps);
}

}  // namespace

Blame blame(Repository& repo, const std::string& path, const std::string& revision) {
  Walk w;
  walk(repo, path, revision, w, 0);
  const std::vector<MeshHistoryStep>& steps = w.last_steps;
  auto& present = w.present;
  Blame b;
  b.path = path;
  b.history_steps = w.commits.size();
  RepoTransaction t(repo, false);
  b.revision = resolve_commit(t.store, t.refs, revision);  // REV itself, which may not change the path
  b.mesh = t.chain.load(steps.back().delta);
  const core::Mesh& m = *b.mesh;
  std::vector<objects::RecordKey> keys = objects::face_keys(m);
  std::vector<int64_t> commit_of_step(w.commits.size(), -1);
  std::vector<uint32_t> owner(keys.size());
  for (size_t f = 0; f < keys.size(); ++f) {
    auto it = present.find(keys[f]);
    if (it == present.end())
      throw Error(ErrorCode::MissingObject, "the stored deltas of '" + path + "' do not add up to its version at " +
                                                revision + " (run mvcs fsck)");
    owner[f] = it->second.origin;
    commit_of_step[owner[f]] = 0;
  }
  for (size_t s = 0; s < w.commits.size(); ++s) {
    if (commit_of_step[s] < 0) continue;
    commit_of_step[s] = int64_t(b.commits.size());
    BlameCommit c;
    c.id = w.commits[s];
    c.commit = t.store.commit(c.id);
    c.step = s;
    b.commits.push_back(std::move(c));
  }
  b.face_commit.resize(keys.size());
  for (size_t f = 0; f < keys.size(); ++f) {
    uint32_t ci = uint32_t(commit_of_step[owner[f]]);
    b.face_commit[f] = ci;
    BlameCommit& c = b.commits[ci];
    ++c.faces;
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
      c.box.add(core::geometry::position(m, m.corner_vertices[k]));
  }
  return b;
}

}  // namespace mvcs::vcs
