#include <iostream>

#include "commands/BashCompletion.h"
#include "commands/Commands.h"

namespace mvcs::commands {

int cmd_completion(Args& a) {
  CLI::App app{"Print the shell completion script, generated from every command's options (the install target "
               "installs it as share/bash-completion/completions/mvcs).\n"
               "  source <(mvcs completion bash)",
               "completion"};
  std::string shell;
  bool quiet = false;
  app.add_option("shell", shell, "The shell: bash")->required()->check(CLI::IsMember({"bash"}));
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    std::cout << bash_completion_script();
    return kOk;
  });
}

}  // namespace mvcs::commands
