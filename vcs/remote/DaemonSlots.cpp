#include "vcs/remote/DaemonSlots.h"

namespace mvcs::vcs {

std::optional<std::string> DaemonSlots::refusal(const std::string& address) const {
  if (by_pid_.size() >= max_clients_) return "too many clients; try again later";
  auto it = per_address_.find(address);
  if (it != per_address_.end() && it->second >= max_per_address_)
    return "too many connections from " + address + " (at most " + std::to_string(max_per_address_) +
           "); try again later";
  return std::nullopt;
}

void DaemonSlots::add(int pid, const std::string& address) {
  by_pid_[pid] = address;
  ++per_address_[address];
}

void DaemonSlots::remove(int pid) {
  auto it = by_pid_.find(pid);
  if (it == by_pid_.end()) return;
  auto a = per_address_.find(it->second);
  if (a != per_address_.end() && --a->second == 0) per_address_.erase(a);
  by_pid_.erase(it);
}

}  // namespace mvcs::vcs
