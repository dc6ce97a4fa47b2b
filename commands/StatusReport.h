// git status's long form, as `mvcs status` prints it and `stash pop/apply` after they
// put changes back: the branch, the merge in progress, staged, unstaged and untracked
// paths (meshes with their face counts by exact identity), and git's closing line.
#pragma once

#include <ostream>

#include "vcs/ops/Status.h"

namespace mvcs::commands {

void print_status(std::ostream& out, const vcs::Status& s);

}  // namespace mvcs::commands
