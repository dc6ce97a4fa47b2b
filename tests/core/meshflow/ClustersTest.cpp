#include "core/meshflow/Clusters.h"

#include <gtest/gtest.h>

namespace mvcs::core::meshflow {
namespace {

TEST(MeshFlowClusters, UndoneWorkIsRemovedButUnchangedRunsAreNot) {
  // States: 1 cube; 2 after extrude; back to 1 by undo; a camera move in between.
  std::vector<Operation> ops{{"add", "topo_c", 1}, {"select", "select", 1}, {"extrude", "topo_a", 2},
                             {"rotate", "cam", 2},  {"undo", "undo", 1},    {"select", "select", 1},
                             {"translate", "trans", 3}};
  auto levels = cluster_levels(ops);
  std::vector<uint32_t> kept;
  for (const auto& c : levels[1]) kept.insert(kept.end(), c.ops.begin(), c.ops.end());
  EXPECT_EQ(kept, (std::vector<uint32_t>{0, 1, 5, 6}));
  // select select trans -> level 4 one select, level 5 one cluster with the edit.
  EXPECT_EQ(levels[5].size(), 2u);
}

TEST(MeshFlowClusters, EachLevelMergesItsPattern) {
  std::vector<Operation> ops{{"rotate", "cam", 1},  {"rotate", "cam", 1},       {"hide", "vis", 1},
                             {"select", "select", 1}, {"rotate", "cam", 1},     {"select", "select", 1},
                             {"extrude", "topo_a", 2}, {"translate", "trans", 3}, {"rotate", "cam", 3},
                             {"scale", "trans", 4},   {"select", "select", 4},  {"extrude", "topo_a", 5},
                             {"merge_vertices", "topo_b", 6}};
  auto l = cluster_levels(ops);
  EXPECT_EQ(l[2].size(), 12u);  // cam cam -> one
  EXPECT_EQ(l[3].size(), 11u);  // (cam) vis -> one view
  EXPECT_EQ(l[4].size(), 9u);   // select view select -> one select
  EXPECT_EQ(l[5].size(), 7u);   // select+extrude, select+extrude
  EXPECT_EQ(l[6].size(), 5u);   // translate view scale -> one transform
  EXPECT_EQ(l[7].size(), 5u);   // no two neighbours share an operation
  EXPECT_EQ(l[8].size(), 4u);   // extrude with its transforms
  EXPECT_EQ(l[9].size(), 3u);   // extrude with merge_vertices
  EXPECT_EQ(l[10].size(), 2u);  // the two extrude-led clusters become one
}

}  // namespace
}  // namespace mvcs::core::meshflow
