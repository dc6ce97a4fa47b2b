// What every command shares: parsing with CLI11, the exit-code contract, error messages.
//
// Exit codes: 0 ok; 1 the answer is "no" (differences, problems, nothing to commit, a
// hook that said no, changes that do not apply cleanly); 2 an error (bad usage, bad
// input, a refusal), with a message on stderr and the repository left as it was.
//
// The policy lives here and nowhere else: a command returns kOk or kNo for the answers
// it prints, and lets every error propagate to run_command(), which prints it and
// returns exit_code_for() its code. A command catches a vcs::Error only to do something
// other than report it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "vcs/base/Error.h"

namespace mvcs::commands {

inline constexpr int kOk = 0, kNo = 1, kError = 2;

// Arguments of one command: argv[0] is the command's name.
struct Args {
  int argc;
  char** argv;
  std::vector<std::string> after_dashdash;  // what followed a literal "--"
  // When set, run_command() hands it the command's App instead of parsing and running
  // (commands/CommandTable.h: describe_command, for help, completion and man pages).
  const std::function<void(CLI::App&)>* describe = nullptr;
};

// Splits off what follows "--" (git's path separator), which CLI11 must not see.
Args split_args(int argc, char** argv);

// kNo for the errors that are answers (ErrorCode::HookFailed, ErrorCode::Conflict: git
// exits 1 for them too), kError for every other.
int exit_code_for(vcs::ErrorCode code);

// Parses `args` into `app`, then runs `body` and maps errors to exit codes and messages.
int run_command(CLI::App& app, Args& args, const std::function<int()>& body);

// Adds -q/--quiet, which every command accepts.
void add_quiet(CLI::App& app, bool& quiet);

}  // namespace mvcs::commands
