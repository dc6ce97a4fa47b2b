#include "vcs/pictures/PictureTitle.h"

#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {

std::string printable_line(std::string text, size_t max) {
  text = text.substr(0, text.find('\n'));
  for (char& c : text)
    if (c < 32 || c > 126) c = '?';
  return text.size() > max ? text.substr(0, max - 3) + "..." : text;
}

std::string commit_label(Repository& repo, const objects::ObjectId& commit) {
  RepoTransaction t(repo, false);
  return commit.short_hex(7) + " '" + printable_line(t.store.commit(commit).message, 40) + "'";
}

std::string commit_label(Repository& repo, std::string_view revision) {
  objects::ObjectId id;
  {
    RepoTransaction t(repo, false);
    id = resolve_commit(t.store, t.refs, revision);
  }
  return commit_label(repo, id);
}

}  // namespace mvcs::vcs
