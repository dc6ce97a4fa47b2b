#include <iostream>

#include "commands/Commands.h"
#include "vcs/Repository.h"

namespace mvcs::commands {

int cmd_init(Args& a) {
  CLI::App app{"Create an empty mvcs repository in DIR (default: the current directory).", "init"};
  std::string dir = ".";
  bool quiet = false;
  app.add_option("dir", dir, "Directory to create the repository in");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    vcs::Repository repo = vcs::Repository::init(dir);
    if (!quiet) std::cout << "Initialized empty mvcs repository in " << repo.dir().string() << "/\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
