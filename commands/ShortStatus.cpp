#include "commands/ShortStatus.h"

#include <cstdio>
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

// git's quote_path: a path with a quote, a backslash, a control or a non-ASCII byte (v1:
// also a space) goes in double quotes, C-escaped (octal for the bytes).
std::string quoted(const std::string& path, bool nul, bool space_too = true) {
  if (nul) return path;
  bool plain = true;
  for (unsigned char c : path) plain &= (c > 0x20 || (c == ' ' && !space_too)) && c < 0x7f && c != '"' && c != '\\';
  if (plain) return path;
  std::string out = "\"";
  for (unsigned char c : path) {
    if (c == '"' || c == '\\') out += std::string("\\") + char(c);
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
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
        out << unmerged_xy(*u) << ' ' << quoted(path, o.nul) << end;
      else
        out << "u " << unmerged_xy(*u) << " N... " << mode(u->base) << ' ' << mode(u->ours) << ' ' << mode(u->theirs)
            << ' ' << mode(u->ours) << ' ' << id(u->base) << ' ' << id(u->ours) << ' ' << id(u->theirs) << ' '
            << quoted(path, o.nul, false) << end;
      continue;
    }
    const PathChange* st = e.staged;
    const bool renamed = st && st->kind == PathChange::Kind::Renamed;
    if (o.version == 1) {
      out << xy(e, ' ') << ' ';
      if (renamed) out << (o.nul ? path + '\0' + st->from : quoted(st->from, false) + " -> " + quoted(path, false));
      else out << quoted(path, o.nul);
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
      out << (st->old_entry->content == st->new_entry->content ? "R100 " : "R50 ") << quoted(path, o.nul, false)
          << (o.nul ? '\0' : '\t') << quoted(st->from, o.nul, false);
    else
      out << quoted(path, o.nul, false);
    out << end;
  }
  for (const auto& p : s.untracked_collapsed)
    out << (o.version == 1 ? "?? " : "? ") << quoted(p, o.nul, o.version == 1) << end;
}

}  // namespace mvcs::commands
