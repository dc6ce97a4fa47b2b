// MeshFlow's 11 levels of operation clusters (thesis ch. 2.6, Table 2.3, with the
// definitions of issue 6, which rule where the damaged table differs).
//
// Tags: "cam" and "vis" are view operations; "select"; "trans"; "topo_a", "topo_b",
// "topo_c" are topology edits; anything else (e.g. "undo") is none of these.
//   0  every operation.
//   1  undone work removed: when an operation's state (the mesh after it, by content)
//      equals the state after an earlier kept operation j and some kept operation after
//      j changed the mesh, the operations after j up to and including it are dropped.
//   2  each run of consecutive cam becomes one.
//   3  each run of view operations becomes one.
//   4  each run select (view select)* becomes one select (the net selection).
//   5  a select with the edit (trans or topo*) that follows it, views between.
//   6  runs of transforms, views between, become one (the net positions).
//   7  runs of the same operation (by name: extrude with extrude), views between.
//   8  a topology cluster with the transform clusters that follow it, views between.
//   9  a topo_a cluster with the topo_b clusters that follow it, views between.
//  10  runs of level-9 clusters become one: neighbours led by the same operation (an
//      extrude cluster with the next extrude cluster), views between.
// Every level merges neighbours of the one before (level 1 only drops), so the cluster
// counts never rise. Pure functions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mvcs::core::meshflow {

struct Operation {
  std::string op;   // e.g. "extrude"
  std::string tag;  // e.g. "topo_a"
  uint32_t state = 0;  // the mesh after the operation: equal numbers, equal content
};

struct Cluster {
  std::vector<uint32_t> ops;  // operation indices, ascending
  std::string kind;           // the tag it acts as at the next level ("view" for views)
  std::string op;             // the operation name it acts as (level 7)
};

inline constexpr int kLevels = 11;

// levels[L] for L = 0..10.
std::vector<std::vector<Cluster>> cluster_levels(const std::vector<Operation>& ops);

}  // namespace mvcs::core::meshflow
