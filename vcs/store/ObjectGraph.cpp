#include "vcs/store/ObjectGraph.h"

#include <functional>

#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"
#include "objects/Tag.h"
#include "objects/Tree.h"
#include "objects/Commit.h"
#include "vcs/base/Error.h"
#include "vcs/store/Index.h"
#include "vcs/store/RefLog.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

std::vector<std::pair<ObjectId, ObjectType>> object_references(ObjectType type, std::string_view bytes, bool decode_fully) {
  std::vector<std::pair<ObjectId, ObjectType>> out;
  switch (type) {
    case ObjectType::Commit: {
      auto c = objects::decode_commit(bytes);
      out.emplace_back(c.tree, ObjectType::Tree);
      for (const auto& p : c.parents) out.emplace_back(p, ObjectType::Commit);
      break;
    }
    case ObjectType::Tree:
      for (const auto& e : objects::decode_tree(bytes).entries)
        out.emplace_back(e.id, e.kind == objects::EntryKind::Blob   ? ObjectType::Blob
                               : e.kind == objects::EntryKind::Mesh ? ObjectType::MeshDelta
                                                                    : ObjectType::Tree);
      break;
    case ObjectType::Tag: {
      auto t = objects::decode_tag(bytes);
      out.emplace_back(t.object, t.type);
      break;
    }
    case ObjectType::MeshDelta: {
      if (decode_fully) objects::decode_delta(bytes);
      auto s = objects::read_delta_summary(bytes);
      if (s.base) out.emplace_back(*s.base, ObjectType::MeshDelta);
      break;
    }
    case ObjectType::MeshSnapshot:
      if (decode_fully) objects::decode_snapshot(bytes);
      break;
    case ObjectType::Blob:
      break;
  }
  return out;
}

ObjectGraph walk_objects(const ObjectStore& store, bool verify, Progress* progress) {
  ObjectGraph g;
  Transaction& txn = store.transaction();
  std::vector<std::pair<ObjectId, std::string>> stack;  // id, who referenced it
  txn.scan(Table::Refs, "", [&](std::string_view name, std::string_view value) {
    if (value.rfind("ref: ", 0) == 0) return true;
    if (auto id = ObjectId::from_hex(value)) stack.emplace_back(*id, "ref " + std::string(name));
    else g.problems.push_back("ref " + std::string(name) + ": not an object id: " + std::string(value));
    return true;
  });
  txn.scan(Table::State, "", [&](std::string_view name, std::string_view value) {
    if (auto id = ObjectId::from_hex(value)) stack.emplace_back(*id, "state " + std::string(name));
    return true;
  });
  RefLog(txn).for_each([&](std::string_view ref, size_t n, const std::optional<RefLogEntry>& e, std::string_view line) {
    const std::string where = "reflog " + short_ref_name(ref) + "@{" + std::to_string(n) + "}";
    if (!e) {
      g.problems.push_back(where + ": malformed entry: " + std::string(line));
      return true;
    }
    if (e->old_id) stack.emplace_back(*e->old_id, where);
    stack.emplace_back(e->new_id, where);
    return true;
  });
  txn.scan(Table::Index, "", [&](std::string_view path, std::string_view value) {
    try {
      IndexEntry e = decode_index_entry(value);
      stack.emplace_back(e.id, "index entry " + std::string(path));
      if (e.kind == objects::EntryKind::Mesh) g.claimed_content.emplace(e.id, e.content);
    } catch (const objects::CorruptObject& err) {
      g.problems.push_back("index entry " + std::string(path) + ": " + err.what());
    }
    return true;
  });

  ProgressScope bar(progress, "Walking objects", 0);
  std::set<ObjectId> damaged;  // reported once, however many objects name them
  while (!stack.empty()) {
    auto [id, from] = stack.back();
    stack.pop_back();
    if (g.reachable.count(id) || damaged.count(id)) continue;
    std::optional<StoredObject> o;
    try {
      o = store.get(id);
      if (!o) {
        g.problems.push_back("missing object " + id.hex() + " (referenced by " + from + ")");
        continue;
      }
      if (verify && objects::hash_object(o->type, o->bytes) != id) {
        g.problems.push_back("object " + id.hex() + ": bytes do not match its id");
        damaged.insert(id);
        continue;
      }
      g.reachable.emplace(id, o->type);
      g.order.push_back(id);
      bar.advance(g.reachable.size());
      switch (o->type) {
        case ObjectType::Commit: {
          auto c = objects::decode_commit(o->bytes);
          stack.emplace_back(c.tree, "commit " + id.short_hex());
          for (const auto& p : c.parents) stack.emplace_back(p, "commit " + id.short_hex());
          break;
        }
        case ObjectType::Tree:
          for (const auto& e : objects::decode_tree(o->bytes).entries) {
            stack.emplace_back(e.id, "tree " + id.short_hex() + " entry " + e.name);
            if (e.kind == objects::EntryKind::Mesh) g.claimed_content.emplace(e.id, e.content);
          }
          break;
        case ObjectType::Tag:
          stack.emplace_back(objects::decode_tag(o->bytes).object, "tag " + id.short_hex());
          break;
        case ObjectType::MeshDelta: {
          // fsck must decode the whole delta; reachability only needs its prefix.
          if (verify) objects::decode_delta(o->bytes);
          auto s = objects::read_delta_summary(o->bytes);
          g.delta_base[id] = s.base;
          g.delta_result[id] = s.result;
          if (s.base) stack.emplace_back(*s.base, "delta " + id.short_hex());
          break;
        }
        case ObjectType::Blob:
        case ObjectType::MeshSnapshot:
          break;
      }
    } catch (const std::exception& e) {
      g.problems.push_back("object " + id.hex() + ": " + e.what());
      damaged.insert(id);
    }
  }
  // Keyframes of reachable deltas are kept with them.
  txn.scan(Table::Keyframes, "", [&](std::string_view key, std::string_view value) {
    if (key.size() != ObjectId::kSize || value.size() != ObjectId::kSize) {
      g.problems.push_back("keyframe entry with a malformed key or value");
      return true;
    }
    ObjectId delta = ObjectId::from_raw(key), kf = ObjectId::from_raw(value);
    if (!g.reachable.count(delta) || g.reachable.count(kf)) return true;
    if (auto type = store.type_of(kf)) {
      g.reachable.emplace(kf, *type);
      g.order.push_back(kf);
      g.keyframe_only.insert(kf);
    } else {
      g.problems.push_back("keyframe " + kf.hex() + " of mesh delta " + delta.hex() + " is missing");
    }
    return true;
  });
  return g;
}

void for_each_mesh_version(const ObjectStore& store, const ObjectGraph& g,
                           const std::function<bool(const ObjectId&, const core::Mesh&)>& visit,
                           std::vector<std::string>& problems, Progress* progress) {
  std::map<ObjectId, std::vector<ObjectId>> children;
  std::vector<ObjectId> roots;
  for (const auto& [id, base] : g.delta_base) {
    if (!base) roots.push_back(id);
    else if (g.delta_base.count(*base)) children[*base].push_back(id);
  }
  ProgressScope bar(progress, "Rebuilding meshes", g.delta_base.size());
  uint64_t done = 0;
  // Depth-first with an explicit stack: a chain's mesh moves from version to version and
  // is copied only where two versions share a base.
  struct Frame {
    ObjectId id;
    std::shared_ptr<const core::Mesh> base;
  };
  std::vector<Frame> stack;
  for (const auto& r : roots) stack.push_back({r, nullptr});
  while (!stack.empty()) {
    Frame f = std::move(stack.back());
    stack.pop_back();
    bar.advance(++done);
    std::shared_ptr<core::Mesh> mesh;
    try {
      objects::MeshDelta d = store.delta(f.id);
      mesh = std::make_shared<core::Mesh>(objects::apply_delta(f.base.get(), d));
    } catch (const std::exception& e) {
      problems.push_back("mesh delta " + f.id.hex() + ": " + e.what());
      continue;
    }
    f.base.reset();
    if (!visit(f.id, *mesh)) return;
    auto it = children.find(f.id);
    if (it == children.end()) continue;
    for (const auto& c : it->second) stack.push_back({c, mesh});
  }
}

}  // namespace mvcs::vcs
