#include "vcs/history/ReadObject.h"

#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {

NamedObject read_object(Repository& repo, const std::string& name) {
  RepoTransaction t(repo, false);
  objects::ObjectId id = resolve_object(t.store, t.refs, name);
  return {id, t.store.read(id, true), t.store.stored_size(id)};
}

}  // namespace mvcs::vcs
