#include "commands/StatusReport.h"

#include <algorithm>

#include "commands/ChangeFormat.h"
#include "commands/MergeReport.h"

namespace mvcs::commands {
namespace {

void print_section(std::ostream& out, const char* title, const char* hint, const std::vector<vcs::PathChange>& changes) {
  if (changes.empty()) return;
  out << title << "\n  " << hint << "\n";
  for (const auto& c : changes) {
    std::string word = change_word(c) + ":";
    out << "\t" << word << std::string(12 - std::min<size_t>(12, word.size()), ' ')
        << (c.kind == vcs::PathChange::Kind::Renamed ? c.from + " -> " + c.path : c.path);
    if (!c.unreadable.empty()) out << " (does not parse: " << c.unreadable << ")";
    else if (c.same_mesh != vcs::SameMesh::No) out << " (" << same_mesh_name(c.same_mesh) << ")";
    else if (c.mesh) out << " (" << face_counts(c) << ")";
    out << "\n";
  }
  out << "\n";
}

}  // namespace

void print_status(std::ostream& out, const vcs::Status& s) {
  if (s.branch) out << "On branch " << *s.branch << "\n";
  else if (s.head) out << "HEAD detached at " << s.head->short_hex() << "\n";
  else out << "HEAD is missing (run mvcs fsck)\n";
  if (!s.head) out << "\nNo commits yet\n";
  out << "\n";
  if (s.merge) print_unmerged(*s.merge);
  print_section(out, "Changes to be committed:", "(use \"mvcs restore --staged <file>...\" to unstage)", s.staged);
  print_section(out, "Changes not staged for commit:",
                "(use \"mvcs add <file>...\" to stage, \"mvcs restore <file>...\" to discard)", s.unstaged);
  if (!s.untracked.empty()) {
    out << "Untracked files:\n  (use \"mvcs add <file>...\" to track)\n";
    for (const auto& p : s.untracked) out << "\t" << p << "\n";
    out << "\n";
  }
  if (any_mesh(s.staged) || any_mesh(s.unstaged)) out << kExactIdentityNote << "\n";
  if (s.merge) return;  // the merge block above says what is left
  if (s.clean()) out << "nothing to commit, working tree clean\n";
  else if (s.staged.empty() && s.unstaged.empty())
    out << "nothing added to commit but untracked files present (use \"mvcs add\" to track)\n";
  else if (s.staged.empty()) out << "no changes added to commit\n";
}

}  // namespace mvcs::commands
