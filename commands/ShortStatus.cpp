#include "commands/ShortStatus.h"

#include <map>

namespace mvcs::commands {
using vcs::PathChange;

namespace {

const std::string kNoMode = "000000";

char letter(const PathChange& c) {
  switch (c.kind) {
    case PathChange::Kind::Added: return 'A';
    case PathChange::Kind::Deleted: return 'D';
    case PathChange::Kind::Renamed: return 'R';
    case PathChange::Kind::Modified: break;
  }
  return 'M';
}

std::string mode(const std::optional<vcs::FileEntry>& e) {
  if (!e) return kNoMode;
  return e->executable ? "100755" : "100644";
}

std::string id(const std::optional<vcs::FileEntry>& e) {
  return e ? e->id.hex() : std::string(objects::ObjectId{}.hex().size(), '0');
}

// One path's two sides.
struct Entry {
  const PathChange* staged = nullptr;
  const PathChange* unstaged = nullptr;
  const vcs::UnmergedPath* unmerged = nullptr;  // then neither of the above
};

std::string xy(const Entry& e, char none) {
  return {e.staged ? letter(*e.staged) : none, e.unstaged ? letter(*e.unstaged) : none};
}

std::string unmerged_xy(const vcs::UnmergedPath& u) {
  using K = vcs::UnmergedPath::Kind;
  if (u.kind == K::DeletedByThem) return "UD";
  if (u.kind == K::DeletedByUs) return "DU";
  return u.base ? "UU" : "AA";
}

}  // namespace

void print_short_status(std::ostream& out, const vcs::Status& s, const ShortStatusOptions& o) {
  const char end = o.nul ? '\0' : '\n';
  if (o.branch && o.version == 2) {
    out << "# branch.oid " << (s.head ? s.head->hex() : "(initial)") << end;
    out << "# branch.head " << (s.branch ? *s.branch : "(detached)") << end;
  } else if (o.branch) {
    out << "## " << (s.branch ? (s.head ? *s.branch : "No commits yet on " + *s.branch) : "HEAD (no branch)") << end;
  }
  std::map<std::string, Entry> paths;
  for (const auto& c : s.staged) paths[c.path].staged = &c;
  for (const auto& c : s.unstaged) paths[c.path].unstaged = &c;
  if (s.merge)
    for (const auto& u : s.merge->unmerged) paths[u.path] = Entry{nullptr, nullptr, &u};
  for (const auto& [path, e] : paths) {
    if (const vcs::UnmergedPath* u = e.unmerged) {
      if (o.version == 1)
        out << unmerged_xy(*u) << ' ' << path << end;
      else
        out << "u " << unmerged_xy(*u) << " N... " << mode(u->base) << ' ' << mode(u->ours) << ' ' << mode(u->theirs)
            << ' ' << mode(u->ours) << ' ' << id(u->base) << ' ' << id(u->ours) << ' ' << id(u->theirs) << ' ' << path
            << end;
      continue;
    }
    const PathChange* st = e.staged;
    const bool renamed = st && st->kind == PathChange::Kind::Renamed;
    if (o.version == 1) {
      out << xy(e, ' ') << ' ';
      if (renamed) out << (o.nul ? path + '\0' + st->from : st->from + " -> " + path);
      else out << path;
      out << end;
      continue;
    }
    // HEAD's entry, the index's and the work tree's.
    std::optional<vcs::FileEntry> head = st ? st->old_entry : (e.unstaged ? e.unstaged->old_entry : std::nullopt);
    std::optional<vcs::FileEntry> index = st ? st->new_entry : head;
    std::optional<vcs::FileEntry> work = e.unstaged ? e.unstaged->new_entry : index;
    out << (renamed ? "2 " : "1 ") << xy(e, '.') << " N... " << mode(head) << ' ' << mode(index) << ' ' << mode(work)
        << ' ' << id(head) << ' ' << id(index) << ' ';
    if (renamed)
      out << (st->old_entry->content == st->new_entry->content ? "R100 " : "R50 ") << path << (o.nul ? '\0' : '\t')
          << st->from;
    else
      out << path;
    out << end;
  }
  for (const auto& p : s.untracked_collapsed) out << (o.version == 1 ? "?? " : "? ") << p << end;
}

}  // namespace mvcs::commands
