// merge_case.py's triples (../shared/tools): base/ours/theirs.obj, and expected.obj for
// apart and same edits, generated into the harness's io/ directory for CLI tests.
#pragma once

#include <string>
#include <vector>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {

enum class Mode { Apart, Same, Overlap };

// Generates the triple for edits e1 (ours) and e2 (theirs) on shared mesh `mesh` and
// returns its directory (io/TAG). Records a failure when the generator fails.
inline fs::path make_merge_case(CliHarness& h, const std::string& mesh, const std::string& e1, const std::string& e2,
                                int seed, Mode mode, bool seams) {
  std::string tag = mesh + "-" + e1 + "-" + e2 + "-" + std::to_string(int(mode)) + (seams ? "-seams" : "");
  fs::path dir = h.io() / tag;
  std::vector<std::string> gen{python3(), shared_tool("merge_case.py").string(), shared_data("meshes/" + mesh).string(),
                               dir.string(), e1, e2, std::to_string(seed)};
  if (mode == Mode::Same) gen.push_back("--same");
  if (mode == Mode::Overlap) gen.push_back("--overlap");
  if (seams) gen.push_back("--seams");
  CliResult g = h.run_program(gen);
  EXPECT_EQ(g.exit, 0) << g.describe();
  return dir;
}

}  // namespace mvcs::test
