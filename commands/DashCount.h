// git's `log -5` and `reflog -5`: an argument "-N" (before "--") means "-n N".
#pragma once

#include <string>
#include <vector>

#include "commands/CommandRunner.h"

namespace mvcs::commands {

// `given` with each "-N" written "-n" "N". The result's argv points into `words` and
// `argv`, which must outlive it; `describe` and what followed "--" are kept.
Args expand_dash_counts(const Args& given, std::vector<std::string>& words, std::vector<char*>& argv);

}  // namespace mvcs::commands
