#include <iostream>

#include "commands/Commands.h"
#include "vcs/repo/Repository.h"

namespace mvcs::commands {

int cmd_init(Args& a) {
  CLI::App app{"Create an empty mvcs repository in DIR (default: the current directory).", "init"};
  std::string dir = ".";
  bool quiet = false, bare = false;
  app.add_option("dir", dir, "Directory to create the repository in");
  app.add_flag("--bare", bare, "DIR is the repository itself, with no work tree (for sharing)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    vcs::Repository repo = bare ? vcs::Repository::init_bare(dir) : vcs::Repository::init(dir);
    if (!quiet) std::cout << "Initialized empty " << (bare ? "bare " : "") << "mvcs repository in " << repo.dir().string() << "/\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
