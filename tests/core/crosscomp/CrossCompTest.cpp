#include "core/crosscomp/CrossComp.h"
#include "core/crosscomp/Touching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include "tests/SharedData.h"

namespace mvcs::core::crosscomp {
namespace {
namespace fs = std::filesystem;

// The scout task's five workflows (artist0 the author), every snapshot file in order.
struct ScoutTask {
  std::vector<std::vector<Mesh>> meshes;
  std::vector<Workflow> workflows;
  std::vector<size_t> undos;  // recorded ed.undo steps per artist
  Comparison c;

  ScoutTask() {
    fs::path root = test::shared_data() / "workflows" / "scout-task";
    for (int a = 0; a < 5; ++a) {
      fs::path dir = root / ("artist" + std::to_string(a));
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".obj") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      auto& m = meshes.emplace_back();
      for (const auto& f : files) m.push_back(test::load_mesh(f));
      std::ifstream steps(dir / "steps.jsonl");
      size_t n = 0;
      for (std::string line; std::getline(steps, line);) n += line.find("\"ed.undo\"") != std::string::npos;
      undos.push_back(n);
    }
    for (const auto& m : meshes) {
      auto& w = workflows.emplace_back();
      for (const auto& mesh : m) w.snapshots.push_back(&mesh);
    }
    c = compare_workflows(workflows);
  }
  size_t last(size_t w) const { return c.first[w + 1] - 1; }
};

const ScoutTask& scout() {
  static const ScoutTask s;
  return s;
}

TEST(CrossComp, ScoutMatrixIsSymmetricWithAZeroDiagonal) {
  const auto& c = scout().c;
  ASSERT_EQ(c.size(), c.first.back());
  ASSERT_EQ(c.distance.size(), c.size() * c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c.at(i, i), 0);
    for (size_t j = 0; j < i; ++j) {
      ASSERT_EQ(c.at(i, j), c.at(j, i));
      ASSERT_GE(c.at(i, j), 0);
    }
  }
  EXPECT_GT(c.labels.global, 0u);
  EXPECT_GT(c.labels.local, 0u);
}

TEST(CrossComp, TheSharedStartingCubeIsAtDistanceZeroAcrossWorkflows) {
  const auto& c = scout().c;
  for (size_t w = 1; w < 5; ++w) EXPECT_EQ(c.at(c.first[0], c.first[w]), 0) << "artist" << w;
}

TEST(CrossComp, SnapshotsAdjacentInTimeAreCloserThanRandomPairs) {
  const auto& c = scout().c;
  double adjacent = 0, random = 0;
  size_t na = 0, nr = 0;
  for (size_t w = 0; w < 5; ++w)
    for (size_t i = c.first[w]; i + 1 < c.first[w + 1]; ++i, ++na) adjacent += c.at(i, i + 1);
  uint64_t x = 12345;
  for (; nr < 20000; ++nr) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    size_t i = (x >> 33) % c.size();
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    size_t j = (x >> 33) % c.size();
    random += c.at(i, j);
  }
  adjacent /= static_cast<double>(na);
  random /= static_cast<double>(nr);
  EXPECT_LT(adjacent * 4, random) << "adjacent " << adjacent << ", random " << random;
}

TEST(CrossComp, TheArtistWithTheMostUndosIsFurthestFromTheAuthor) {
  const auto& s = scout();
  size_t most = size_t(std::max_element(s.undos.begin() + 1, s.undos.end()) - s.undos.begin());
  std::vector<double> mean(5, 0);
  for (size_t w = 1; w < 5; ++w) {
    auto d = s.c.closest_distances(w, 0);
    for (double x : d) mean[w] += x / static_cast<double>(d.size());
  }
  for (size_t w = 1; w < 5; ++w)
    if (w != most) EXPECT_GT(mean[most], mean[w]) << "artist" << most << " (" << s.undos[most] << " undos) vs artist" << w;
}

TEST(CrossComp, EachFinalIsCloserToTheAuthorsFinalThanToTheCube) {
  const auto& s = scout();
  for (size_t w = 1; w < 5; ++w)
    EXPECT_LT(s.c.at(s.last(w), s.last(0)), s.c.at(s.last(w), s.c.first[0])) << "artist" << w;
}

TEST(CrossComp, ScrubbingRunsForwardAlongTheAuthorsTimelineAndStaysNearTheNearest) {
  const auto& c = scout().c;
  for (size_t w = 1; w < 5; ++w) {
    std::vector<size_t> rows = c.scrub(0, w);
    ASSERT_EQ(rows.size(), c.first[1]);
    double scrubbed = 0, nearest = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      ASSERT_GE(rows[i], c.first[w]);
      ASSERT_LT(rows[i], c.first[w + 1]);
      if (i) EXPECT_GE(rows[i], rows[i - 1]) << "artist" << w << " at the author's " << i;
      EXPECT_EQ(c.closest(i, w), rows[i]);
      scrubbed += c.at(i, rows[i]);
      double best = c.at(i, c.first[w]);
      for (size_t j = c.first[w]; j < c.first[w + 1]; ++j) best = std::min(best, c.at(i, j));
      nearest += best;
    }
    // The order costs little closeness: within 6% of the unordered nearest, on average.
    EXPECT_LT(scrubbed, nearest * 1.06) << "artist" << w;
    EXPECT_EQ(rows.front(), c.first[w]);  // the shared cube
  }
}

TEST(CrossComp, IdenticalWorkflowsAreAtDistanceZeroEverywhere) {
  const auto& s = scout();
  std::vector<Workflow> twice{s.workflows[1], s.workflows[1]};
  twice[0].snapshots.resize(30);
  twice[1].snapshots.resize(30);
  auto c = compare_workflows(twice);
  for (size_t i = 0; i < 30; ++i) EXPECT_EQ(c.at(i, 30 + i), 0) << i;
  EXPECT_EQ(c.labels.local, 0u);  // every face has its twin
}

TEST(CrossComp, ResultsDoNotDependOnThreads) {
  const auto& s = scout();
  std::vector<Workflow> w{s.workflows[0], s.workflows[3]};
  w[0].snapshots.resize(40);
  w[1].snapshots.resize(40);
  CrossCompOptions one;
  one.threads = 1;
  auto a = compare_workflows(w, one), b = compare_workflows(w);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.labels.label, b.labels.label);
}

TEST(CrossCompTouching, AFarRegionTouchesNothingAndTheWholeSpaceEveryChange) {
  const auto& s = scout();
  auto none = touching_snapshots(s.workflows, s.c.labels, {1000, 1000, 1000}, 1);
  for (const auto& w : none) EXPECT_TRUE(w.empty());
  auto all = touching_snapshots(s.workflows, s.c.labels, {0, 0, 0}, 1e9);
  for (size_t w = 0; w < 5; ++w) {
    const auto& snaps = s.workflows[w].snapshots;
    size_t changed = 0;
    for (size_t i = 1; i < snaps.size(); ++i) {
      bool differs = snaps[i]->positions != snaps[i - 1]->positions ||
                     snaps[i]->corner_vertices != snaps[i - 1]->corner_vertices;
      changed += differs;
      bool listed = std::binary_search(all[w].begin(), all[w].end(), i);
      if (!differs) EXPECT_FALSE(listed) << "artist" << w << " snapshot " << i << " changed nothing";
    }
    // Every change of geometry or faces is a change of some labelled face (a change that
    // only renumbers vertices is none).
    EXPECT_GE(all[w].size() * 10, changed * 9) << "artist" << w;
  }
  // A small region: a subset of the whole, and labels carry it to other workflows.
  double r = default_touch_radius(s.workflows);
  EXPECT_GT(r, 0);
  auto some = touching_snapshots(s.workflows, s.c.labels, {1, 1, 1}, r);
  for (size_t w = 0; w < 5; ++w) {
    EXPECT_LT(some[w].size(), all[w].size()) << "artist" << w;
    for (size_t i : some[w]) EXPECT_TRUE(std::binary_search(all[w].begin(), all[w].end(), i));
  }
}

}  // namespace
}  // namespace mvcs::core::crosscomp
