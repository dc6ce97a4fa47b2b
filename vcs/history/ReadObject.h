// Plumbing: one stored object by name (id, short id or ref), verified against its id.
#pragma once

#include <string>

#include "objects/ObjectId.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct NamedObject {
  objects::ObjectId id;
  StoredObject object;
  size_t stored_size = 0;  // compressed bytes in the store
};

NamedObject read_object(Repository& repo, const std::string& name);

}  // namespace mvcs::vcs
