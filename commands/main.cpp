// mvcs: version control for polygonal meshes. Dispatches `mvcs COMMAND ARGS...`.
#include <malloc.h>

#include <cstdio>
#include <string_view>

#include "commands/CommandTable.h"

int main(int argc, char** argv) {
  using namespace mvcs::commands;
  // A command builds and drops meshes of hundreds of MB; glibc's default gives each large
  // buffer its own mmap and returns it on free, so every rebuild faulted its pages in
  // again (13% of a checkout of a 496k-face mesh, bench/bench_strokes.sh). Keep freed
  // memory for reuse within the process instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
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
