#include "vcs/ops/Salvage.h"

#include <map>
#include <optional>

#include "objects/ContentHash.h"
#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"
#include "vcs/store/LmdbBackend.h"
#include "vcs/store/ObjectGraph.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;
using objects::ObjectId;

namespace {

struct Node {
  bool copied = false;
  objects::ObjectType type = objects::ObjectType::Blob;
  std::vector<ObjectId> children;  // a commit's: its tree, then its parents
};

// Reads from the damaged copy, starting a fresh transaction after every failure: what
// LMDB raised may have left the old one unusable.
class DamagedReader {
 public:
  explicit DamagedReader(Backend& b) : backend_(b), txn_(b.begin(false)) {}
  // Runs `f` on a transaction; on failure stores the reason in `why` and returns false.
  template <class F>
  bool attempt(F f, std::string& why) {
    try {
      f(*txn_);
      return true;
    } catch (const std::exception& e) {
      why = e.what();
      txn_.reset();
      txn_ = backend_.begin(false);
      return false;
    }
  }

 private:
  Backend& backend_;
  std::unique_ptr<Transaction> txn_;
};

// Copies the objects reachable from `roots` that read back sound; returns what was found.
std::map<ObjectId, Node> copy_reachable(DamagedReader& in, Backend& out, const std::vector<std::pair<ObjectId, std::string>>& roots,
                                        SalvageResult& r, Progress* progress) {
  std::map<ObjectId, Node> nodes;
  auto dst = out.begin(true);
  std::optional<ObjectStore> store_out(std::in_place, *dst);
  size_t batch = 0;
  std::vector<std::pair<ObjectId, std::string>> stack(roots.rbegin(), roots.rend());
  ProgressScope bar(progress, "Salvaging objects", 0);
  while (!stack.empty()) {
    auto [id, from] = stack.back();
    stack.pop_back();
    if (nodes.count(id)) continue;
    Node& n = nodes[id];
    std::optional<StoredObject> o;
    std::string why;
    bool read = in.attempt([&](Transaction& t) { o = ObjectStore(t).get(id); }, why);
    if (read && !o) why = "missing";
    if (read && o && objects::hash_object(o->type, o->bytes) != id) why = "its bytes do not match its id";
    std::vector<std::pair<ObjectId, objects::ObjectType>> refs;
    if (why.empty()) {
      try {
        refs = object_references(o->type, o->bytes, true);
      } catch (const std::exception& e) {
        why = std::string("does not decode: ") + e.what();
      }
    }
    if (!why.empty()) {
      r.unreadable.push_back("object " + id.hex() + " (referenced by " + from + "): " + why);
      continue;
    }
    store_out->put_with_id(id, o->type, o->bytes);
    n.copied = true;
    n.type = o->type;
    ++r.objects_copied;
    bar.advance(r.objects_copied);
    for (const auto& [child, type] : refs) {
      n.children.push_back(child);
      stack.emplace_back(child, std::string(type_name(o->type)) + " " + id.short_hex());
    }
    // Commit in batches: a transaction keeps every write until it commits.
    if ((batch += o->bytes.size()) > (size_t(256) << 20)) {
      dst->commit();
      dst = out.begin(true);
      store_out.emplace(*dst);
      batch = 0;
    }
  }
  dst->commit();
  return nodes;
}

// Whether `root` and everything it reaches were copied (post-order, no recursion).
bool complete(const std::map<ObjectId, Node>& nodes, const ObjectId& root, std::map<ObjectId, bool>& known) {
  std::vector<std::pair<ObjectId, size_t>> stack{{root, 0}};
  while (!stack.empty()) {
    auto& [id, next] = stack.back();
    if (known.count(id) && next == 0) {
      stack.pop_back();
      continue;
    }
    auto it = nodes.find(id);
    if (it == nodes.end() || !it->second.copied) {
      known[id] = false;
      stack.pop_back();
      continue;
    }
    if (next < it->second.children.size()) {
      ObjectId child = it->second.children[next++];
      if (!known.count(child)) stack.emplace_back(child, 0);
      continue;
    }
    bool ok = true;
    for (const auto& c : it->second.children) ok &= known.at(c);
    known[id] = ok;
    stack.pop_back();
  }
  return known.at(root);
}

}  // namespace

SalvageResult salvage(const fs::path& store, const fs::path& dest_in, Progress* progress) {
  fs::path dest = fs::absolute(dest_in).lexically_normal();
  std::error_code ec;
  if (fs::exists(dest, ec)) throw Error(ErrorCode::AlreadyExists, dest.string() + " already exists");
  fs::path scratch = dest.parent_path() / (dest.filename().string() + ".salvage-tmp");
  fs::remove_all(scratch, ec);
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(p, e);
    }
  } cleanup{scratch};

  SalvageResult r;
  auto source = LmdbBackend::open_salvage_copy(store, scratch);
  DamagedReader in(*source);
  std::vector<std::pair<std::string, std::string>> refs;  // name, value
  std::string why;
  if (!in.attempt([&](Transaction& t) {
        t.scan(Table::Refs, "", [&](std::string_view k, std::string_view v) {
          refs.emplace_back(std::string(k), std::string(v));
          return true;
        });
      }, why))
    r.refs_lost.push_back("(the refs after " + (refs.empty() ? std::string("the start") : refs.back().first) +
                          " could not be listed): " + why);
  std::vector<std::pair<ObjectId, std::string>> roots;
  for (const auto& [name, value] : refs)
    if (auto id = ObjectId::from_hex(value)) roots.emplace_back(*id, "ref " + name);

  Repository out = Repository::init_bare(dest);
  auto nodes = copy_reachable(in, out.backend(), roots, r, progress);
  std::map<ObjectId, bool> known;
  auto txn = out.begin(true);
  Refs out_refs(*txn);
  std::optional<std::string> head;
  for (const auto& [name, value] : refs) {
    if (value.rfind("ref: ", 0) == 0) {
      if (name == kHead) head = value.substr(5);
      continue;
    }
    auto id = ObjectId::from_hex(value);
    if (!id) {
      r.refs_lost.push_back(name + ": not an object id");
    } else if (!complete(nodes, *id, known)) {
      // Back along first parents to the newest commit whose history is whole.
      std::optional<ObjectId> at = id;
      size_t back = 0;
      while (at && !complete(nodes, *at, known)) {
        auto it = nodes.find(*at);
        bool commit = it != nodes.end() && it->second.copied && it->second.type == objects::ObjectType::Commit;
        at = commit && it->second.children.size() > 1 ? std::optional(it->second.children[1]) : std::nullopt;
        ++back;
      }
      if (!at) {
        r.refs_lost.push_back(name + ": part of what it reaches could not be read");
        continue;
      }
      out_refs.set_detached(name, *at);
      r.refs_lost.push_back(name + ": restored at " + at->short_hex(7) + ", " + std::to_string(back) +
                            " commit(s) back; the newer ones reach what could not be read");
    } else {
      out_refs.set_detached(name, *id);
      r.refs_restored.push_back(name);
    }
  }
  if (head) out_refs.set_symbolic(kHead, *head);
  txn->commit();
  return r;
}

}  // namespace mvcs::vcs
