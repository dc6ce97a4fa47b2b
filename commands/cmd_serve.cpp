#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "commands/Commands.h"
#include "vcs/remote/Serve.h"

namespace mvcs::commands {

int cmd_serve(Args& a) {
  CLI::App app{"Serve one client on standard input and output (what ssh runs on the remote side).", "serve"};
  std::string path;
  bool stdio = false, quiet = false;
  app.add_flag("--stdio", stdio, "Speak the protocol on stdin/stdout")->required();
  app.add_option("path", path, "The repository (its work tree, or a bare repository)")->required();
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    ::signal(SIGPIPE, SIG_IGN);
    // The remote shell does not expand a quoted "~/": do it as git's upload-pack does.
    if (path == "~" || path.rfind("~/", 0) == 0)
      if (const char* home = std::getenv("HOME")) path = std::string(home) + path.substr(1);
    // Every failure goes to the client as an 'E' frame, which it prints; printing it here
    // too would show it twice, since ssh passes this process's stderr to the same user.
    try {
      vcs::Repository repo = [&] {
        try {
          // One process per ssh connection, each a reader of the same store.
          return vcs::Repository::open_at(path, vcs::LmdbOptions{.max_readers = vcs::kServerReaders});
        } catch (const std::exception& e) {
          vcs::FdChannel out(-1, ::dup(STDOUT_FILENO));
          vcs::write_error(out, e.what());
          throw;
        }
      }();
      vcs::FdChannel channel(::dup(STDIN_FILENO), ::dup(STDOUT_FILENO));
      vcs::serve(repo, channel, vcs::ServeOptions{});
    } catch (const std::exception&) {
      return kError;
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
