// mvcs: version control for polygonal meshes. Dispatches `mvcs COMMAND ARGS...`.
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "commands/CommandTable.h"

namespace {

// Grows the heap by 256 MiB of address space (no memory until touched) advised for
// transparent huge pages, which Debian's default THP mode ("madvise") gives only to
// memory that asks. Why: rebuilding a dense mesh touches a few hundred MB of fresh heap,
// and on a virtual machine each 4 KiB page fault costs microseconds. A checkout of the
// 496k-face ogre took 12,600 faults and 0.23 s; with this, about 1,000 and 0.12 s
// (bench/bench_strokes.sh, docs/benchmarks.md). With trimming off the heap keeps the
// range, and what malloc carves from it is faulted in 2 MiB at a time. The advice may
// be refused (THP "never") or the heap may not grow (a low `ulimit -v`); then nothing
// changes.
void advise_huge_heap() {
  constexpr uintptr_t kHuge = 2u << 20;
  constexpr size_t kReserve = 256u << 20;
  mallopt(M_TOP_PAD, kReserve);
  void* block = malloc(1u << 20);  // below the mmap threshold: taken from the heap, which grows
  const auto begin = (reinterpret_cast<uintptr_t>(block) + kHuge - 1) & ~(kHuge - 1);
  const auto end = reinterpret_cast<uintptr_t>(sbrk(0)) & ~(kHuge - 1);
  if (block && end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  free(block);
  mallopt(M_TOP_PAD, 128u << 10);  // glibc's default
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mvcs::commands;
  // A command builds and drops meshes of hundreds of MB; glibc's default gives each large
  // buffer its own mmap and returns it on free, so every rebuild faulted its pages in
  // again (13% of a checkout of a 496k-face mesh, bench/bench_strokes.sh). Keep freed
  // memory for reuse within the process instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // The second core's work (hashing, read-back checks) allocates from the main heap
  // too, so it gets the huge pages below: in arenas of their own, its allocations
  // faulted in 4 KiB at a time (first add of the ogre: 457 ms, against 352 in one arena).
  mallopt(M_ARENA_MAX, 1);
  advise_huge_heap();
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
