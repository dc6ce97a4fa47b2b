#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/remote/RemoteUrl.h"
#include "vcs/remote/Remotes.h"

namespace mvcs::commands {

int cmd_remote(Args& a) {
  CLI::App app{"Manage remotes: 'remote' lists them, 'remote -v' with URLs, 'remote add NAME URL', "
               "'remote remove NAME'.", "remote"};
  std::vector<std::string> words;
  bool quiet = false, verbose = false;
  app.add_option("words", words, "add NAME URL | remove NAME | rm NAME");
  app.add_flag("-v,--verbose", verbose, "Show URLs");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    if (words.empty()) {
      if (quiet) return kOk;
      for (const auto& r : vcs::list_remotes(repo)) {
        if (verbose) std::cout << r.name << "\t" << r.url << " (fetch)\n" << r.name << "\t" << r.url << " (push)\n";
        else std::cout << r.name << "\n";
      }
      return kOk;
    }
    if (words[0] == "add") {
      if (words.size() != 3) throw CLI::ValidationError("usage: mvcs remote add NAME URL");
      vcs::add_remote(repo, words[1], vcs::absolute_local_url(words[2]));
      return kOk;
    }
    if (words[0] == "remove" || words[0] == "rm") {
      if (words.size() != 2) throw CLI::ValidationError("usage: mvcs remote remove NAME");
      vcs::remove_remote(repo, words[1]);
      return kOk;
    }
    throw CLI::ValidationError("unknown subcommand '" + words[0] + "' (add, remove)");
  });
}

}  // namespace mvcs::commands
