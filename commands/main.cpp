// mvcs: version control for polygonal meshes. Dispatches `mvcs COMMAND ARGS...`.
#include <cstdio>
#include <string_view>

#include "commands/CommandTable.h"

int main(int argc, char** argv) {
  using namespace mvcs::commands;
  if (argc < 2) {
    print_usage(stderr);
    return kError;
  }
  std::string_view cmd = argv[1];
  if (cmd == "--help" || cmd == "-h") {
    print_usage(stdout);
    return kOk;
  }
  if (cmd == "--version") {
    std::printf("mvcs version 0.1.0\n");
    return kOk;
  }
  if (const CommandInfo* c = find_command(cmd)) {
    auto args = split_args(argc - 1, argv + 1);
    return c->run(args);
  }
  std::fprintf(stderr, "mvcs: error: '%s' is not an mvcs command. See 'mvcs --help'.\n", argv[1]);
  return kError;
}
