#include "core/distance/SnapshotDistance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "core/crosscomp/CrossComp.h"
#include "tests/SharedData.h"

namespace mvcs::core::distance {
namespace {
namespace fs = std::filesystem;

// Three of the scout task's workflows, 40 snapshots each, labelled as CrossComp labels
// them (faces carried along each workflow, finals and identical faces across).
struct Labelled {
  std::vector<std::vector<Mesh>> meshes;
  std::vector<crosscomp::Workflow> workflows;
  crosscomp::Labels labels;
  std::unique_ptr<crosscomp::WorkflowGraphs> graphs;

  Labelled() {
    for (int a : {0, 2, 4}) {
      auto& m = meshes.emplace_back();
      for (int s = 0; s < 40; ++s) {
        char name[64];
        std::snprintf(name, sizeof name, "workflows/scout-task/artist%d/%04d.obj", a, s);
        m.push_back(test::load_mesh(name));
      }
    }
    for (const auto& m : meshes) {
      auto& w = workflows.emplace_back();
      for (const auto& mesh : m) w.snapshots.push_back(&mesh);
    }
    graphs = std::make_unique<crosscomp::WorkflowGraphs>(workflows, 2);
    crosscomp::CrossCompOptions o;
    crosscomp::Correspondences c;
    for (size_t w = 0; w < workflows.size(); ++w) {
      c.steps.push_back(crosscomp::intra_steps(*graphs, w, o));
      c.finals.push_back(crosscomp::inter_final(*graphs, w, o));
      c.aligned.emplace_back();
    }
    labels = crosscomp::label_faces(*graphs, c);
  }
  std::vector<std::vector<LabelledGraph>> sequences() const {
    std::vector<std::vector<LabelledGraph>> out(graphs->workflows());
    for (size_t w = 0; w < out.size(); ++w)
      for (size_t s = 0; s < graphs->snapshots(w); ++s) out[w].push_back({&graphs->at(w, s), &labels.label[w][s]});
    return out;
  }
  uint32_t label_count() const { return uint32_t(labels.global + labels.local); }
};

const Labelled& scout() {
  static const Labelled l;
  return l;
}

// The by-label correspondence of two labelled snapshots.
Correspondence by_label(const LabelledGraph& a, const LabelledGraph& b, uint32_t label_count) {
  Correspondence c;
  c.face_a_to_b.assign(a.labels->size(), kUnmatched);
  c.face_b_to_a.assign(b.labels->size(), kUnmatched);
  std::vector<int32_t> in_b(label_count, kUnmatched);
  for (size_t f = 0; f < b.labels->size(); ++f) in_b[(*b.labels)[f]] = int32_t(f);
  for (size_t f = 0; f < a.labels->size(); ++f)
    if (int32_t g = in_b[(*a.labels)[f]]; g != kUnmatched) {
      c.face_a_to_b[f] = g;
      c.face_b_to_a[size_t(g)] = int32_t(f);
    }
  return c;
}

TEST(SnapshotDistance, EveryPairIsTheEditDistancesFaceTermsComputedInFull) {
  const auto& s = scout();
  auto seq = s.sequences();
  SnapshotDistanceOptions o;
  o.terms.faces_only = true;
  o.terms.absolute_normals = true;
  o.scale = 3.7;
  auto d = snapshot_distances(seq, s.label_count(), o);
  std::vector<const LabelledGraph*> all;
  for (const auto& w : seq)
    for (const auto& g : w) all.push_back(&g);
  const size_t n = all.size();
  ASSERT_EQ(d.size(), n * n);
  EditDistanceOptions full = o.terms;
  full.scale = o.scale;
  size_t checked = 0;
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(d[i * n + i], 0);
    for (size_t j = i + 1; j < n; ++j) {
      ASSERT_EQ(d[i * n + j], d[j * n + i]);
      const auto &a = *all[i], &b = *all[j];
      double want = edit_cost(*a.graph, *b.graph, by_label(a, b, s.label_count()), full).total /
                    double(a.graph->face_count() + b.graph->face_count());
      // Each term is rounded to 2^-36; a pair sums a few thousand of them.
      ASSERT_NEAR(d[i * n + j], want, 1e-8) << "snapshots " << i << " and " << j;
      ++checked;
    }
  }
  EXPECT_EQ(checked, n * (n - 1) / 2);
}

TEST(SnapshotDistance, TheOrderOfTheSequencesAndThreadsChangeNothing) {
  const auto& s = scout();
  auto seq = s.sequences();
  SnapshotDistanceOptions one;
  one.terms.faces_only = true;
  one.threads = 1;
  SnapshotDistanceOptions two = one;
  two.threads = 2;
  auto a = snapshot_distances(seq, s.label_count(), one);
  EXPECT_EQ(a, snapshot_distances(seq, s.label_count(), two));
  // Each snapshot alone in a sequence of its own: every pair in full, no steps.
  std::vector<std::vector<LabelledGraph>> single;
  for (const auto& w : seq)
    for (const auto& g : w) single.push_back({g});
  EXPECT_EQ(a, snapshot_distances(single, s.label_count(), one));
  // An empty sequence adds no rows.
  auto with_empty = seq;
  with_empty.insert(with_empty.begin() + 1, std::vector<LabelledGraph>{});
  with_empty.emplace_back();
  EXPECT_EQ(a, snapshot_distances(with_empty, s.label_count(), one));
  // Time reversed: other steps, the same sums.
  std::vector<std::vector<LabelledGraph>> reversed = seq;
  for (auto& w : reversed) std::reverse(w.begin(), w.end());
  auto r = snapshot_distances(reversed, s.label_count(), one);
  const size_t n = 120, m = 40;
  auto row = [&](size_t i) { return (i / m) * m + (m - 1 - i % m); };  // a snapshot's place reversed
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) ASSERT_EQ(a[i * n + j], r[row(i) * n + row(j)]) << i << ", " << j;
}

TEST(SnapshotDistance, BadLabelsAreRefused) {
  const auto& s = scout();
  std::vector<uint32_t> twice = s.labels.label[0][5];
  ASSERT_GE(twice.size(), 2u);
  twice[1] = twice[0];
  std::vector<std::vector<LabelledGraph>> seq{{{&s.graphs->at(0, 5), &twice}}};
  EXPECT_THROW(snapshot_distances(seq, s.label_count(), {}), std::invalid_argument);
  std::vector<uint32_t> beyond = s.labels.label[0][5];
  beyond[0] = s.label_count();
  seq = {{{&s.graphs->at(0, 5), &beyond}}};
  EXPECT_THROW(snapshot_distances(seq, s.label_count(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace mvcs::core::distance
