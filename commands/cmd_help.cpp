#include <iostream>

#include "commands/CommandTable.h"
#include "commands/Commands.h"
#include "commands/ManPages.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

int cmd_help(Args& a) {
  CLI::App app{"Print a command's help, as 'mvcs COMMAND --help' does; without one, the list of commands.\n"
               "  mvcs help merge\n"
               "  mvcs help --man DIR      (writes the man pages, mvcs.1 and mvcs-COMMAND.1, into DIR)",
               "help"};
  std::string command, man_dir;
  bool quiet = false;
  app.add_option("command", command, "The command to describe");
  app.add_option("--man", man_dir, "Write every man page into this directory (what the install target does)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    if (!man_dir.empty()) {
      if (!command.empty()) throw CLI::ValidationError("--man", "writes every page: it takes no command");
      size_t n = write_man_pages(man_dir);
      if (!quiet) std::cout << "wrote " << n << " man pages into " << man_dir << "\n";
      return kOk;
    }
    if (command.empty()) {
      print_usage(stdout);
      return kOk;
    }
    const CommandInfo* c = find_command(command);
    if (!c) throw vcs::Error(vcs::ErrorCode::NotFound, "'" + command + "' is not an mvcs command. See 'mvcs --help'.");
    describe_command(*c, [](CLI::App& described) { std::cout << described.help(); });
    return kOk;
  });
}

}  // namespace mvcs::commands
