#include <iostream>

#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Branches.h"
#include "vcs/worktree/PathSpec.h"

namespace mvcs::commands {

int cmd_tag(Args& a) {
  CLI::App app{"List tags (-l PATTERN: those matching a glob like 'v1.*'); with NAME tag REV (default HEAD), "
               "annotated with -m; -d deletes.", "tag"};
  std::string name, rev = "HEAD", message;
  bool quiet = false, del = false, list = false;
  app.add_option("name", name, "Tag to create or delete");
  app.add_option("revision", rev, "What to tag");
  app.add_option("-m,--message", message, "Make an annotated tag with this message");
  app.add_flag("-d,--delete", del, "Delete the tag");
  app.add_flag("-l,--list", list, "List the tags, those matching PATTERN (a glob) when one is given");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    if (del) {
      if (name.empty()) throw CLI::RequiredError("name");
      auto id = vcs::delete_tag(repo, name);
      if (!quiet) std::cout << "Deleted tag '" << name << "' (was " << id.short_hex(7) << ")\n";
      return kOk;
    }
    if (!name.empty() && !list) {
      std::optional<std::string> msg;
      if (app.count("-m")) msg = message;
      vcs::create_tag(repo, name, rev, msg, msg ? current_identity(repo) : objects::Signature{});
      return kOk;
    }
    if (quiet) return kOk;
    for (const auto& t : vcs::list_tags(repo))
      if (name.empty() || ::fnmatch(name.c_str(), t.name.c_str(), 0) == 0) std::cout << t.name << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
