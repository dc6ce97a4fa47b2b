#include "vcs/store/FlatTree.h"

#include <algorithm>

#include "objects/CorruptObject.h"

namespace mvcs::vcs {
using objects::EntryKind;
using objects::ObjectId;

namespace {

void read_into(const ObjectStore& store, const ObjectId& id, const std::string& prefix, FlatTree& out, int depth) {
  if (depth > 256) throw objects::CorruptObject("tree " + id.hex() + ": nested too deep");
  objects::Tree t = store.tree(id);
  for (const auto& e : t.entries) {
    std::string path = prefix.empty() ? e.name : prefix + "/" + e.name;
    if (e.kind == EntryKind::Tree) {
      read_into(store, e.id, path, out, depth + 1);
      continue;
    }
    out[path] = FileEntry{e.kind, e.executable, e.id, e.content};
  }
}

// Writes the tree for the paths in [begin, end), which all start with `prefix`.
ObjectId write_range(ObjectStore& store, FlatTree::const_iterator begin, FlatTree::const_iterator end,
                     size_t prefix_len) {
  objects::Tree t;
  for (auto it = begin; it != end;) {
    std::string_view rest = std::string_view(it->first).substr(prefix_len);
    size_t slash = rest.find('/');
    if (slash == std::string_view::npos) {
      const FileEntry& f = it->second;
      t.entries.push_back({std::string(rest), f.kind, f.executable, f.id, f.content});
      ++it;
      continue;
    }
    std::string dir(rest.substr(0, slash));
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
  read_into(store, tree, "", out, 0);
  return out;
}

FlatTree read_commit_files(const ObjectStore& store, const std::optional<ObjectId>& commit) {
  if (!commit) return {};
  return read_flat_tree(store, store.commit(*commit).tree);
}

ObjectId write_flat_tree(ObjectStore& store, const FlatTree& files) {
  return write_range(store, files.begin(), files.end(), 0);
}

}  // namespace mvcs::vcs
