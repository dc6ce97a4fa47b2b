#include "vcs/ReadObject.h"

#include "vcs/RepoTransaction.h"
#include "vcs/Revision.h"

namespace mvcs::vcs {

NamedObject read_object(Repository& repo, const std::string& name) {
  RepoTransaction t(repo, false);
  objects::ObjectId id = resolve_object(t.store, t.refs, name);
  return {id, t.store.read(id, true), t.store.stored_size(id)};
}

}  // namespace mvcs::vcs
