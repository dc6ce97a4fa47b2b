#include "vcs/ops/Fsck.h"

#include "objects/CorruptObject.h"
#include "objects/MeshSnapshot.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/ObjectGraph.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {

FsckReport check(Repository& repo, Progress* progress) {
  RepoTransaction t(repo, false);
  FsckReport r;
  ObjectGraph g = walk_objects(t.store, true, progress);
  r.problems = g.problems;
  r.objects = g.reachable.size();

  // Refs must name objects of the right kind; HEAD may be symbolic to an unborn branch.
  t.txn->scan(Table::Refs, "", [&](std::string_view name, std::string_view value) {
    ++r.refs;
    std::string n(name);
    if (value.rfind("ref: ", 0) == 0) {
      if (n != "HEAD") r.problems.push_back("ref " + n + ": only HEAD may be symbolic");
      return true;
    }
    auto id = ObjectId::from_hex(value);
    if (!id) return true;  // reported by the walk
    auto it = g.reachable.find(*id);
    if (it == g.reachable.end()) return true;
    bool branch = n.rfind("refs/heads/", 0) == 0 || n == "HEAD";
    if (branch && it->second != ObjectType::Commit)
      r.problems.push_back("ref " + n + " points to a " + std::string(type_name(it->second)) + ", not a commit");
    if (n.rfind("refs/tags/", 0) == 0 && it->second != ObjectType::Commit && it->second != ObjectType::Tag)
      r.problems.push_back("ref " + n + " points to a " + std::string(type_name(it->second)));
    return true;
  });

  if (!t.refs.raw(kHead)) r.problems.push_back("HEAD is missing");

  // What checkout could not write: a commit whose paths pass the length every reader holds to.
  PathLengths lengths;
  for (const auto& [id, type] : g.reachable) {
    if (type != ObjectType::Commit) continue;
    try {
      longest_path(t.store, t.store.commit(id).tree, lengths);
    } catch (const objects::CorruptObject& e) {
      r.problems.push_back("commit " + id.hex() + ": " + e.what());
    } catch (const std::exception&) {
      // a missing or undecodable tree: the walk reported it
    }
  }

  for (const auto& [delta, content] : g.claimed_content) {
    auto it = g.delta_result.find(delta);
    if (it != g.delta_result.end() && it->second != content)
      r.problems.push_back("mesh delta " + delta.hex() + " produces " + it->second.hex() +
                           " but an entry claims content " + content.hex());
  }
  for_each_mesh_version(
      t.store, g,
      [&](const ObjectId& id, const core::Mesh& mesh) {
        ++r.mesh_versions;
        ObjectId content = objects::mesh_content_id(mesh);
        if (content != g.delta_result.at(id))
          r.problems.push_back("mesh delta " + id.hex() + " rebuilds content " + content.hex() +
                               ", not the " + g.delta_result.at(id).hex() + " it records");
        if (auto kf = t.chain.keyframe(id)) {
          ++r.keyframes;
          try {
            if (objects::mesh_content_id(t.chain.keyframe_mesh(*kf)) != content)
              r.problems.push_back("keyframe of " + id.hex() + " is not the mesh it caches");
          } catch (const std::exception& e) {
            r.problems.push_back("keyframe " + kf->hex() + " of " + id.hex() + ": " + e.what());
          }
        }
        return true;
      },
      r.problems, progress);

  size_t stored = 0;
  try {
    for (auto& p : t.store.pack().check()) r.problems.push_back(std::move(p));
    stored = t.store.count();
  } catch (const objects::CorruptObject& e) {  // an index that does not parse
    r.problems.push_back(e.what());
  }
  r.dangling = stored > r.objects ? stored - r.objects : 0;
  return r;
}

}  // namespace

FsckReport fsck(Repository& repo, Progress* progress) {
  try {
    return check(repo, progress);
  } catch (const StorageError& e) {
    return damaged_store_report(e);
  }
}

FsckReport damaged_store_report(const StorageError& e) {
  std::string what = e.what();
  const std::string said = "the store is damaged at the LMDB level";
  FsckReport r;
  r.problems.push_back((what.find(said) == std::string::npos ? said + ": " : std::string()) + what +
                       "; recover it from another copy (mvcs clone), or copy what is readable out of it "
                       "with 'mvcs salvage DEST' (README, \"When the store is damaged\")");
  return r;
}

}  // namespace mvcs::vcs
