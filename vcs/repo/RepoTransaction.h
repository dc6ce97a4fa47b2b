// One transaction on a repository with the views every operation uses on it.
#pragma once

#include <memory>

#include "vcs/store/Index.h"
#include "vcs/store/MeshChain.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/store/Refs.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct RepoTransaction {
  RepoTransaction(Repository& repo, bool write)
      : txn(repo.begin(write)), store(*txn, repo.settings().compression_level), refs(*txn), index(*txn),
        chain(store, repo.settings()) {}
  void commit() { txn->commit(); }

  std::unique_ptr<Transaction> txn;
  ObjectStore store;
  Refs refs;
  Index index;
  MeshChain chain;
};

}  // namespace mvcs::vcs
