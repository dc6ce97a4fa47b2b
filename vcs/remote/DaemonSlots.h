// Which clients the daemon serves at once: at most `max_clients` in all and at most
// `max_per_address` from any one address, so that one host (a slowloris, or a runaway
// script) cannot take every slot while the deadlines of DaemonOptions run. Bookkeeping
// only: the accept loop owns the processes. Not thread-safe (one accept loop).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace mvcs::vcs {

class DaemonSlots {
 public:
  DaemonSlots(size_t max_clients, size_t max_per_address)
      : max_clients_(max_clients), max_per_address_(max_per_address) {}

  // Why a new client from `address` must be turned away (the message it is sent), or
  // nullopt when it may be served.
  std::optional<std::string> refusal(const std::string& address) const;
  // A client from `address` is being served by process `pid`.
  void add(int pid, const std::string& address);
  // Process `pid` ended (an unknown pid is ignored).
  void remove(int pid);
  size_t live() const { return by_pid_.size(); }

 private:
  size_t max_clients_, max_per_address_;
  std::map<int, std::string> by_pid_;
  std::map<std::string, size_t> per_address_;
};

}  // namespace mvcs::vcs
