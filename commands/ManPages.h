// Man pages generated from the commands' CLI11 definitions (commands/CommandTable.h), so
// they say exactly what each command parses: mvcs.1 (the command list) and one
// mvcs-NAME.1 per command (`man mvcs-merge`), in roff's man macros.
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "commands/CommandTable.h"

namespace mvcs::commands {

// The page of one command: NAME, SYNOPSIS (the usage line), DESCRIPTION (the App's
// description), OPTIONS (each option and positional with its help text).
std::string man_page(const CommandInfo& command, CLI::App& app);

// The page of mvcs itself: every command with its summary.
std::string man_index_page();

// Writes mvcs.1 and every mvcs-NAME.1 into `dir` (created if missing); returns how many.
// Raises vcs::Error(Io) naming the file that cannot be written.
size_t write_man_pages(const std::filesystem::path& dir);

}  // namespace mvcs::commands
