// What `switch` and `checkout` print after moving HEAD, as git does.
#pragma once

#include <iostream>

#include "vcs/ops/Checkout.h"

namespace mvcs::commands {

inline void print_switch(const vcs::SwitchResult& r) {
  if (!r.branch) {
    std::cerr << "HEAD is now at " << r.commit.short_hex(7) << " (detached)\n";
    return;
  }
  std::cerr << (r.created ? "Switched to a new branch '" : "Switched to branch '") << *r.branch << "'\n";
}

}  // namespace mvcs::commands
