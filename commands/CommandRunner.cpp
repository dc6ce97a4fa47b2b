#include "commands/CommandRunner.h"

#include <cstdio>
#include <iostream>

#include "objects/CorruptObject.h"

namespace mvcs::commands {

Args split_args(int argc, char** argv) {
  Args a{argc, argv, {}};
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) == "--") {
      a.argc = i;
      for (int j = i + 1; j < argc; ++j) a.after_dashdash.emplace_back(argv[j]);
      break;
    }
  return a;
}

int exit_code_for(vcs::ErrorCode code) {
  return code == vcs::ErrorCode::HookFailed || code == vcs::ErrorCode::Conflict ? kNo : kError;
}

void add_quiet(CLI::App& app, bool& quiet) { app.add_flag("-q,--quiet", quiet, "Print nothing but errors"); }

int run_command(CLI::App& app, Args& args, const std::function<int()>& body) {
  std::string name = "mvcs " + app.get_name();
  app.name(name);  // so that usage reads "mvcs log [OPTIONS]"
  if (args.describe) {
    (*args.describe)(app);
    return kOk;
  }
  try {
    app.parse(args.argc, args.argv);
  } catch (const CLI::CallForHelp& e) {
    std::cout << app.help();
    return kOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << "mvcs: error: " << e.what() << "\n" << "Run '" << name << " --help' for usage.\n";
    return kError;
  }
  try {
    return body();
  } catch (const CLI::Error& e) {
    // Option values only the command itself can validate (sizes, views, operand counts).
    std::cerr << "mvcs: error: " << e.what() << "\n" << "Run '" << name << " --help' for usage.\n";
  } catch (const vcs::Error& e) {
    int code = exit_code_for(e.code());
    // An answer is not an error: "mvcs: the pre-commit hook failed ...".
    std::cerr << (code == kNo ? "mvcs: " : "mvcs: error: ") << e.what() << "\n";
    return code;
  } catch (const objects::CorruptObject& e) {
    std::cerr << "mvcs: error: corrupt repository: " << e.what() << " (run mvcs fsck)\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "mvcs: error: out of memory\n";
  } catch (const std::exception& e) {
    // core::ParseError, render::RenderUnavailable, vcs::StorageError and the rest: one
    // prefix for every error, as git's "fatal:" is one.
    std::cerr << "mvcs: error: " << e.what() << "\n";
  }
  return kError;
}

}  // namespace mvcs::commands
