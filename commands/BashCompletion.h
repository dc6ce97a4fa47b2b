// The bash completion script, generated from the commands' CLI11 definitions
// (commands/CommandTable.h) so it cannot drift from what they parse: command names after
// `mvcs`, each command's options after a '-', and for its operands what they name
// (branch and tag names, as `mvcs branch` and `mvcs tag` list them; remote names; paths).
// Installed as share/bash-completion/completions/mvcs by the install target.
#pragma once

#include <string>

namespace mvcs::commands {

std::string bash_completion_script();

}  // namespace mvcs::commands
