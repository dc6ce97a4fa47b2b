// The table of mvcs commands: name, entry point and one-line summary, in the order
// `mvcs --help` lists them. main() dispatches through it; `help`, the bash completion and
// the man pages read each command's CLI11 definition through describe_command(), so
// what they say cannot drift from what the command parses.
#pragma once

#include <cstdio>
#include <functional>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/CommandRunner.h"

namespace mvcs::commands {

struct CommandInfo {
  const char* name;
  int (*run)(Args&);
  const char* summary;
};

const std::vector<CommandInfo>& command_table();

// The command named `name`, or nullptr.
const CommandInfo* find_command(std::string_view name);

// Calls `see` with the command's CLI::App as it would parse (named "mvcs NAME"), without
// running the command: nothing is parsed, opened or printed.
void describe_command(const CommandInfo& command, const std::function<void(CLI::App&)>& see);

// `mvcs --help`: the usage line and the command list.
void print_usage(FILE* out);

}  // namespace mvcs::commands
