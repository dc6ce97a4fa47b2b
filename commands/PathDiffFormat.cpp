#include "commands/PathDiffFormat.h"

#include <algorithm>

#include "commands/ChangeFormat.h"
#include "commands/MeshDiffFormat.h"

namespace mvcs::commands {
using Kind = vcs::PathChange::Kind;

namespace {

std::string shown_path(const vcs::PathDiff& d) { return d.kind == Kind::Renamed ? d.from + " => " + d.path : d.path; }

size_t file_bytes(const std::optional<vcs::DiffFile>& f) { return f ? f->bytes.size() : 0; }

}  // namespace

std::string same_mesh_line(const std::string& path, vcs::SameMesh s) {
  if (s == vcs::SameMesh::FormattingOnly) return path + ": formatting only (the same mesh, other bytes)";
  return path + ": " + same_mesh_name(s) + " (the same mesh)";
}

const char* diff_status_name(Kind k) {
  switch (k) {
    case Kind::Added: return "added";
    case Kind::Deleted: return "deleted";
    case Kind::Renamed: return "renamed";
    default: return "modified";
  }
}

std::string diff_summary_line(const vcs::PathDiff& d) {
  if (!d.unreadable.empty()) return d.path + ": does not parse: " + d.unreadable;
  const bool renamed = d.kind == Kind::Renamed;
  const std::string path = shown_path(d);
  if (d.same_mesh != vcs::SameMesh::No) return same_mesh_line(path, d.same_mesh) + (renamed ? " (renamed)" : "");
  if (renamed && d.mesh_diff && d.mesh_diff->unchanged()) return path + ": renamed, the same mesh";
  if (d.mesh_diff) {
    std::string s = mesh_diff_summary(path, *d.mesh_diff);
    if (d.kind == Kind::Renamed) s += " (renamed)";
    if (d.kind == Kind::Added) s += " (new mesh)";
    if (d.kind == Kind::Deleted) s += " (mesh deleted)";
    bool kind_changed = d.old_file && d.new_file && d.old_file->mesh != d.new_file->mesh;
    if (kind_changed) s += d.new_file->mesh ? " (was not a mesh)" : " (no longer a mesh)";
    return s;
  }
  return path + ": " + diff_status_name(d.kind) + " file (" + std::to_string(file_bytes(d.old_file)) + " -> " +
         std::to_string(file_bytes(d.new_file)) + " bytes)";
}

std::string name_status_line(const vcs::PathDiff& d) {
  switch (d.kind) {
    case Kind::Added: return "A\t" + d.path;
    case Kind::Deleted: return "D\t" + d.path;
    case Kind::Modified: return "M\t" + d.path;
    case Kind::Renamed: break;
  }
  int score = 0;
  if (d.mesh_diff) {
    size_t most = std::max(d.mesh_diff->a_faces, d.mesh_diff->b_faces);
    score = most ? int(100 * d.mesh_diff->face_matches.size() / most) : 100;
  } else if (d.old_file && d.new_file) {
    score = d.old_file->content == d.new_file->content ? 100 : 0;
  }
  return "R" + std::string(score < 100 ? "0" : "") + std::to_string(score) + "\t" + d.from + "\t" + d.path;
}

void print_diff_stat(std::ostream& out, const std::vector<vcs::PathDiff>& diffs, const std::string& prefix) {
  constexpr size_t kBar = 40;  // at most this many marks, as git's graph on a narrow terminal
  struct Counts {
    size_t added = 0, deleted = 0, moved = 0;
    size_t total() const { return added + deleted + moved; }
  };
  auto counts = [](const vcs::PathDiff& d) {
    const auto& m = *d.mesh_diff;
    return Counts{m.faces_added.size(), m.faces_deleted.size(),
                  m.vertices_moved.size() + m.vertices_attributes_changed.size() + m.faces_attributes_changed.size()};
  };
  size_t width = 0, most = 0;
  for (const auto& d : diffs) {
    width = std::max(width, shown_path(d).size());
    if (d.mesh_diff) most = std::max(most, counts(d).total());
  }
  Counts sum;
  for (const auto& d : diffs) {
    const std::string path = shown_path(d);
    out << prefix << " " << path << std::string(width - path.size(), ' ') << " | ";
    if (!d.mesh_diff) {
      out << "Bin " << file_bytes(d.old_file) << " -> " << file_bytes(d.new_file) << " bytes\n";
      continue;
    }
    Counts c = counts(d);
    sum.added += c.added;
    sum.deleted += c.deleted;
    sum.moved += c.moved;
    const size_t scale = std::max(most, kBar);
    auto marks = [&](size_t n, char ch) { return std::string((n * kBar + scale - 1) / scale, ch); };
    out << c.total() << " " << marks(c.added, '+') << marks(c.deleted, '-') << marks(c.moved, '~') << "\n";
  }
  out << prefix << " " << diffs.size() << (diffs.size() == 1 ? " file changed" : " files changed");
  if (sum.added) out << ", " << sum.added << (sum.added == 1 ? " face added(+)" : " faces added(+)");
  if (sum.deleted) out << ", " << sum.deleted << (sum.deleted == 1 ? " face deleted(-)" : " faces deleted(-)");
  if (sum.moved) out << ", " << sum.moved << (sum.moved == 1 ? " element moved or changed(~)" : " elements moved or changed(~)");
  out << "\n";
}

void print_patch(std::ostream& out, const vcs::PathDiff& d, const std::string& prefix) {
  const std::string old_name = d.kind == Kind::Renamed ? d.from : d.path;
  out << prefix << "diff --mvcs a/" << old_name << " b/" << d.path << "\n";
  const bool mesh = (d.old_file && d.old_file->mesh) || (d.new_file && d.new_file->mesh);
  if (mesh || !d.unreadable.empty()) {
    out << prefix << diff_summary_line(d) << "\n";
    return;
  }
  out << prefix << "Binary files " << (d.old_file ? "a/" + old_name : "/dev/null") << " and "
      << (d.new_file ? "b/" + d.path : "/dev/null") << " differ\n";
}

}  // namespace mvcs::commands
