// git's `log -5` and `reflog -5`: an argument "-N" (before "--") means "-n N".
#pragma once

#include <string>
#include <vector>

#include "commands/CommandRunner.h"

namespace mvcs::commands {

// `given` with each "-N" written "-n" "N"; args() points into this object (which
// therefore neither copies nor moves) and keeps `describe` and what followed "--".
class DashCountArgs {
 public:
  explicit DashCountArgs(const Args& given);
  DashCountArgs(const DashCountArgs&) = delete;
  DashCountArgs& operator=(const DashCountArgs&) = delete;
  Args& args() { return args_; }

 private:
  std::vector<std::string> words_;
  std::vector<char*> argv_;
  Args args_;
};

}  // namespace mvcs::commands
