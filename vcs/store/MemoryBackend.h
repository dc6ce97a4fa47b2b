// Backend in memory, for tests and tools: the same semantics as LmdbBackend (one writer
// at a time, all-or-nothing commit, reads see the transaction's own writes), no files.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "vcs/store/Backend.h"

namespace mvcs::vcs {

class MemoryBackend : public Backend {
 public:
  MemoryBackend();
  ~MemoryBackend() override;
  std::unique_ptr<Transaction> begin(bool write) override;

  struct State {
    std::mutex writer;  // held by the one live write transaction
    std::mutex data_mutex;
    std::map<std::string, std::string, std::less<>> tables[kTableCount];
  };

 private:
  std::shared_ptr<State> state_;
};

}  // namespace mvcs::vcs
