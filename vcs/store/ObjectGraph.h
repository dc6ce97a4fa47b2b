// The objects reachable from a repository's roots, and how mesh deltas chain.
//
// Roots are every ref (HEAD, branches, tags), both ids of every reflog entry (as git's gc
// and fsck keep them), every index entry and every value in the State table that is an
// object id. Walking decodes each object to find what it
// references; a missing or undecodable object is reported, not thrown.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/ObjectType.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/base/Progress.h"

namespace mvcs::vcs {

struct ObjectGraph {
  // Reachable objects with their types; the keyframes of reachable deltas among them.
  std::map<objects::ObjectId, objects::ObjectType> reachable;
  // The same ids in the order the walk reached them: down each history from its ref, so
  // neighbours in history are neighbours here (gc packs in this order).
  std::vector<objects::ObjectId> order;
  // Objects reachable only as keyframes (a cache: gc keeps those still wanted).
  std::set<objects::ObjectId> keyframe_only;
  // Mesh deltas: each one's base (absent for first versions) and expected content id.
  std::map<objects::ObjectId, std::optional<objects::ObjectId>> delta_base;
  std::map<objects::ObjectId, objects::ObjectId> delta_result;
  // Content ids that tree entries and index entries claim for each delta.
  std::multimap<objects::ObjectId, objects::ObjectId> claimed_content;
  std::vector<std::string> problems;
};

// The ids an object refers to, each with the type it must have: a commit's tree and
// parents, a tree's entries, a tag's object, a mesh delta's base. With `decode_fully`,
// deltas and snapshots are decoded whole, not just their prefix. Raises CorruptObject.
std::vector<std::pair<objects::ObjectId, objects::ObjectType>> object_references(objects::ObjectType type,
                                                                                 std::string_view bytes,
                                                                                 bool decode_fully);

// With `verify`, every object's bytes are re-hashed against its id.
ObjectGraph walk_objects(const ObjectStore& store, bool verify, Progress* progress = nullptr);

// Visits every reachable delta after its base, handing each the mesh it produces, built
// by applying it to its base's mesh (shared across a chain, copied only where it forks).
// `visit` returns false to stop early.
void for_each_mesh_version(const ObjectStore& store, const ObjectGraph& graph,
                           const std::function<bool(const objects::ObjectId&, const core::Mesh&)>& visit,
                           std::vector<std::string>& problems, Progress* progress = nullptr);

}  // namespace mvcs::vcs
