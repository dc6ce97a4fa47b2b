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
      : txn(repo.begin(write)), store(*txn, repo.settings().compression_level), refs(*txn, repo.ref_mover()), index(*txn),
        chain(store, repo.settings()), repo_(repo) {}
  // Commits; a repository of an older format first records the current one, since what
  // this transaction wrote may use it.
  void commit() {
    repo_.record_format_version();
    txn->commit();
  }

  std::unique_ptr<Transaction> txn;
  ObjectStore store;
  Refs refs;
  Index index;
  MeshChain chain;

 private:
  Repository& repo_;
};

}  // namespace mvcs::vcs
