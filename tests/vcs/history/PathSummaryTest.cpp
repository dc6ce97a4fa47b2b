#include "vcs/history/PathSummary.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <numeric>
#include <unistd.h>

#include "core/depgraph/Levels.h"
#include "objects/MeshRecords.h"
#include "vcs/ops/Add.h"
#include "vcs/ops/CreateCommit.h"
#include "tests/SharedData.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

// Every level of a real file history (shared/data/histories) partitions the commits,
// keeps each step after the steps whose faces it deletes, and rebuilds the final mesh.
TEST(PathSummary, EveryLevelOfTheSharedHistoriesKeepsTheProperties) {
  for (const char* name : {"prusa-i3_x-carriage", "mendel90_sturdy_x_carriage", "minetest_game_door_a",
                           "minetest_game_chest_open"}) {
    fs::path work = fs::temp_directory_path() / ("mvcs-summary-" + std::to_string(::getpid()));
    fs::remove_all(work);
    fs::create_directories(work);
    Repository repo = Repository::in_memory(work);
    std::vector<fs::path> versions;
    for (const auto& e : fs::directory_iterator(test::shared_data() / "histories" / name))
      if (e.path().extension() == ".obj") versions.push_back(e.path());
    std::sort(versions.begin(), versions.end());
    int i = 0;
    for (const auto& v : versions) {
      fs::copy_file(v, work / "part.obj", fs::copy_options::overwrite_existing);
      add(repo, {"part.obj"});
      CommitOptions o;
      o.message = v.filename().string();
      o.author = o.committer = {"T", "t@x", 1700000000 + i++, 0};
      create_commit(repo, o);
    }
    auto s = summarize_path(repo, "part.obj");
    size_t n = s.commits.size();
    ASSERT_GE(n, 3u) << name;
    std::map<std::pair<uint64_t, uint64_t>, int> want;
    for (const auto& k : objects::face_keys(test::load_mesh(work / "part.obj"))) ++want[{k.low, k.high}];
    auto key = [&](uint32_t f) {
      const auto& src = s.faces.source[f];
      const auto& k = (src.added ? s.deltas[src.delta].added : s.deltas[src.delta].deleted).keys[src.face];
      return std::make_pair(k.low, k.high);
    };
    for (size_t steps = 1; steps <= n; ++steps) {
      auto level = s.level(steps);
      ASSERT_EQ(level.size(), steps);
      std::vector<size_t> where(n, SIZE_MAX);
      std::vector<uint32_t> flat;
      for (size_t k = 0; k < level.size(); ++k)
        for (uint32_t c : level[k]) where[c] = k, flat.push_back(c);
      std::sort(flat.begin(), flat.end());
      std::vector<uint32_t> all(n);
      std::iota(all.begin(), all.end(), 0u);
      ASSERT_EQ(flat, all) << name << " level " << steps;
      for (size_t f = 0; f < s.faces.size(); ++f)
        if (s.faces.creator[f] != core::depgraph::kNoDelta && s.faces.deleter[f] != core::depgraph::kNoDelta)
          ASSERT_LE(where[s.faces.creator[f]], where[s.faces.deleter[f]]) << name << " level " << steps;
      std::map<std::pair<uint64_t, uint64_t>, int> have;
      for (const auto& step : level) {
        auto st = s.stats(step);
        for (uint32_t f : st.deleted) ASSERT_GT((have[key(f)]--), 0) << name << " level " << steps;
        for (uint32_t f : st.added) ++have[key(f)];
      }
      std::erase_if(have, [](const auto& kv) { return kv.second == 0; });
      EXPECT_EQ(have, want) << name << " level " << steps;
    }
    fs::remove_all(work);
  }
}

}  // namespace
}  // namespace mvcs::vcs
