#include "vcs/history/MeshHistory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "core/MeshFile.h"
#include "objects/MeshRecords.h"
#include "vcs/ops/Add.h"
#include "vcs/ops/CreateCommit.h"
#include "tests/SharedData.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

TEST(MeshHistory, StepsReplayTheHistoryFaceForFace) {
  fs::path work = fs::temp_directory_path() / ("mvcs-history-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  Repository repo = Repository::in_memory(work);
  std::vector<int> versions;
  for (int i = 0; i <= 120; i += 8) versions.push_back(i);
  for (int i : versions) {
    fs::copy_file(test::boxship(i), work / "ship.obj", fs::copy_options::overwrite_existing);
    { std::ofstream(work / "log.txt") << i; }  // a commit that also changes another file
    add(repo, {""});
    CommitOptions o;
    o.message = "v" + std::to_string(i);
    o.author = o.committer = {"T", "t@x", 1700000000 + i, 0};
    create_commit(repo, o);
  }
  auto steps = mesh_history(repo, "ship.obj");
  ASSERT_LE(steps.size(), versions.size());
  // Replaying the steps as multisets of face identities gives every version exactly.
  std::map<std::pair<uint64_t, uint64_t>, int> faces;
  for (size_t s = 0; s < steps.size(); ++s) {
    EXPECT_TRUE(steps[s].from_stored_delta);
    for (const auto& k : steps[s].deleted.keys) EXPECT_GT((faces[{k.low, k.high}]--), 0);
    for (const auto& k : steps[s].added.keys) ++faces[{k.low, k.high}];
    size_t total = 0;
    for (const auto& [k, n] : faces) total += size_t(n);
    EXPECT_EQ(total, steps[s].faces);
    EXPECT_EQ(steps[s].added.offsets.back(), steps[s].added.corners.size());
  }
  EXPECT_EQ(steps[0].deleted.size(), 0u);
  EXPECT_EQ(steps[0].added.size(), steps[0].faces);
  fs::remove_all(work);
}

}  // namespace
}  // namespace mvcs::vcs
