#include "commands/ChangeFormat.h"

#include <algorithm>

namespace mvcs::commands {
using vcs::PathChange;

const char* const kExactIdentityNote =
    "(faces counted by exact identity: a moved vertex replaces the faces around it; "
    "'mvcs diff' matches them)";

std::string face_counts(const PathChange& c) {
  if (!c.mesh) return "";
  return std::to_string(c.faces_added) + " faces replaced or added, " + std::to_string(c.faces_deleted) + " removed";
}

std::string change_word(const PathChange& c) {
  switch (c.kind) {
    case PathChange::Kind::Added: return "new file";
    case PathChange::Kind::Deleted: return "deleted";
    case PathChange::Kind::Modified: return "modified";
  }
  return "";
}

bool any_mesh(const std::vector<PathChange>& changes) {
  return std::any_of(changes.begin(), changes.end(), [](const PathChange& c) { return c.mesh; });
}

void write_change(JsonWriter& w, const PathChange& c) {
  const char* status = c.kind == PathChange::Kind::Added ? "added" : c.kind == PathChange::Kind::Deleted ? "deleted" : "modified";
  w.begin_object().path_field("path", c.path).field("status", status).field("kind", c.mesh ? "mesh" : "blob");
  if (!c.unreadable.empty()) w.field("unreadable", c.unreadable);
  else if (c.mesh) w.field("faces_added", c.faces_added).field("faces_removed", c.faces_deleted);
  w.end_object();
}

std::string stat_block(const std::vector<PathChange>& changes) {
  size_t width = 0;
  for (const auto& c : changes) width = std::max(width, c.path.size());
  std::string out;
  uint64_t added = 0, removed = 0;
  for (const auto& c : changes) {
    std::string detail = c.mesh ? face_counts(c) : (c.kind == PathChange::Kind::Modified ? "file changed" : change_word(c));
    if (c.mesh && c.kind != PathChange::Kind::Modified) detail += " (" + change_word(c) + ")";
    out += " " + c.path + std::string(width - c.path.size(), ' ') + " | " + detail + "\n";
    added += c.faces_added;
    removed += c.faces_deleted;
  }
  out += " " + std::to_string(changes.size()) + (changes.size() == 1 ? " file changed" : " files changed");
  if (any_mesh(changes))
    out += ", " + std::to_string(added) + " faces replaced or added, " + std::to_string(removed) + " removed";
  out += "\n";
  return out;
}

}  // namespace mvcs::commands
