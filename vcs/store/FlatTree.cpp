#include "vcs/store/FlatTree.h"

#include <algorithm>

#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"

namespace mvcs::vcs {
using objects::EntryKind;
using objects::ObjectId;

namespace {

// `at`: the path that is too long or a name on the way to it ("": somewhere below).
objects::CorruptObject too_long(const ObjectId& tree, std::string_view at) {
  std::string where = at.empty() ? "" : " (at '" + std::string(at.substr(0, 60)) + (at.size() > 60 ? "...')" : "')");
  return objects::CorruptObject("tree " + tree.hex() + ": a path" + where + " is longer than " +
                                std::to_string(objects::kMaxPathBytes) + " bytes: trees nest too deep");
}

void read_into(const ObjectStore& store, const ObjectId& id, const std::string& prefix, FlatTree& out) {
  objects::Tree t = store.tree(id);
  for (const auto& e : t.entries) {
    std::string path = prefix.empty() ? e.name : prefix + "/" + e.name;
    if (path.size() > objects::kMaxPathBytes) throw too_long(id, path);
    if (e.kind == EntryKind::Tree) {
      read_into(store, e.id, path, out);
      continue;
    }
    out[path] = FileEntry{e.kind, e.executable, e.id, e.content};
  }
}

// Writes the tree for the paths in [begin, end), which all start with `prefix`.
ObjectId write_range(ObjectStore& store, FlatTree::const_iterator begin, FlatTree::const_iterator end,
                     size_t prefix_len) {
  objects::Tree t;
  // Nothing is stored that a reader would refuse.
  auto unstorable = [](const std::string& path) {
    return Error(ErrorCode::BadPath, "'" + path + "' cannot be stored: its name or length is not one a tree may hold");
  };
  for (auto it = begin; it != end;) {
    std::string_view rest = std::string_view(it->first).substr(prefix_len);
    size_t slash = rest.find('/');
    if (slash == std::string_view::npos) {
      if (!objects::valid_entry_name(rest) || it->first.size() > objects::kMaxPathBytes) throw unstorable(it->first);
      const FileEntry& f = it->second;
      t.entries.push_back({std::string(rest), f.kind, f.executable, f.id, f.content});
      ++it;
      continue;
    }
    std::string dir(rest.substr(0, slash));
    if (!objects::valid_entry_name(dir)) throw unstorable(it->first);
    std::string dir_prefix = it->first.substr(0, prefix_len) + dir + "/";
    auto stop = it;
    while (stop != end && stop->first.compare(0, dir_prefix.size(), dir_prefix) == 0) ++stop;
    ObjectId sub = write_range(store, it, stop, dir_prefix.size());
    t.entries.push_back({dir, EntryKind::Tree, false, sub, sub});
    it = stop;
  }
  // Map order sorts "a/b" after "a.obj" but a tree sorts entry names; re-sort by name.
  std::sort(t.entries.begin(), t.entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return store.put(objects::ObjectType::Tree, objects::encode_tree(t));
}

}  // namespace

std::optional<FileEntry> find_file(const FlatTree& files, const std::string& path) {
  auto it = files.find(path);
  return it == files.end() ? std::nullopt : std::optional(it->second);
}

FileEntry file_entry(const IndexEntry& e) { return FileEntry{e.kind, e.executable, e.id, e.content}; }

FlatTree staged_files(const std::map<std::string, IndexEntry>& index) {
  FlatTree files;
  for (const auto& [path, e] : index) files.emplace_hint(files.end(), path, file_entry(e));
  return files;
}

FlatTree read_flat_tree(const ObjectStore& store, const ObjectId& tree) {
  FlatTree out;
  read_into(store, tree, "", out);
  return out;
}

size_t longest_path(const ObjectStore& store, const ObjectId& tree, PathLengths& known, size_t prefix) {
  auto it = known.find(tree);
  size_t longest = 0;
  if (it != known.end()) {
    longest = it->second;
  } else {
    for (const auto& e : store.tree(tree).entries) {
      size_t own = prefix + e.name.size();
      if (own > objects::kMaxPathBytes) throw too_long(tree, e.name);
      size_t below = e.kind == EntryKind::Tree ? longest_path(store, e.id, known, own + 1) : 0;
      longest = std::max(longest, e.name.size() + (below ? 1 + below : 0));
    }
    known.emplace(tree, longest);
  }
  if (prefix + longest > objects::kMaxPathBytes) throw too_long(tree, "");
  return longest;
}

FlatTree read_commit_files(const ObjectStore& store, const std::optional<ObjectId>& commit) {
  if (!commit) return {};
  return read_flat_tree(store, store.commit(*commit).tree);
}

ObjectId write_flat_tree(ObjectStore& store, const FlatTree& files) {
  return write_range(store, files.begin(), files.end(), 0);
}

}  // namespace mvcs::vcs
