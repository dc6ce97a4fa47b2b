#include "vcs/ops/ImportSequence.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "core/MeshFile.h"
#include "core/depgraph/Levels.h"
#include "core/meshflow/Clusters.h"
#include "objects/MeshRecords.h"
#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Fsck.h"
#include "vcs/history/MeshHistory.h"
#include "vcs/history/OperationHistory.h"
#include "vcs/history/PathSummary.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "tests/SharedData.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

struct Work {
  fs::path dir;
  Work() {
    dir = fs::temp_directory_path() / ("mvcs-import-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Work() { fs::remove_all(dir); }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

std::vector<nlohmann::json> steps_of(const fs::path& dir) {
  std::ifstream in(dir / "steps.jsonl");
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

ImportOptions options(const fs::path& dir) {
  ImportOptions o;
  o.dir = dir;
  o.author = o.committer = {"T", "t@x", 1700000000, 0};
  return o;
}

std::vector<std::pair<objects::ObjectId, objects::Commit>> first_parent_chain(Repository& repo) {
  RepoTransaction t(repo, false);
  std::vector<std::pair<objects::ObjectId, objects::Commit>> out;
  std::optional<objects::ObjectId> cur = resolve_commit(t.store, t.refs, "HEAD");
  while (cur) {
    auto c = t.store.commit(*cur);
    auto p = c.parents.empty() ? std::nullopt : std::optional(c.parents[0]);
    out.emplace_back(*cur, std::move(c));
    cur = p;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

TEST(ImportSequence, NoOperationIsLostAndEachMeshChangeIsACommit) {
  for (const char* session : {"scout-task/artist1", "scout-task/artist3"}) {
    Work w;
    Repository repo = Repository::in_memory(w.dir);
    fs::path dir = test::shared_data() / "workflows" / session;
    auto r = import_sequence(repo, options(dir));
    EXPECT_EQ(r.path, std::string(fs::path(session).filename()) + ".obj");
    auto lines = steps_of(dir);
    auto chain = first_parent_chain(repo);
    ASSERT_EQ(chain.size(), r.commits.size());
    // Every line, in order, with its fields.
    size_t k = 0;
    for (const auto& [id, c] : chain)
      for (const auto& op : c.operations) {
        ASSERT_LT(k, lines.size());
        const auto& j = lines[k++];
        EXPECT_EQ(op.op, j["op"].get<std::string>());
        EXPECT_EQ(op.tag, j["tag"].get<std::string>());
        EXPECT_TRUE(op.has_camera);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(op.camera[size_t(i)], j["camera"][size_t(i)].get<double>());
        EXPECT_EQ(op.selection, j["selection"].get<std::vector<uint32_t>>());
      }
    EXPECT_EQ(k, lines.size());
    EXPECT_EQ(r.operations, lines.size());
    // A commit per change of content (by parsed mesh), the last op of each its cause.
    std::vector<objects::ObjectId> contents;
    for (const auto& j : lines) {
      auto m = test::load_mesh(dir / j["snapshot"].get<std::string>());
      auto id = objects::mesh_content_id(m);
      if (contents.empty() || contents.back() != id) contents.push_back(id);
    }
    EXPECT_EQ(r.mesh_commits, contents.size());
    auto history = mesh_history(repo, r.path);
    EXPECT_EQ(history.size(), contents.size());
    // The final commit, if any, changes no file.
    if (r.commits.size() > r.mesh_commits) EXPECT_EQ(chain.back().second.tree, chain[chain.size() - 2].second.tree);
    EXPECT_TRUE(fs::exists(w.dir / r.path));
    EXPECT_TRUE(fsck(repo).problems.empty());
  }
}

TEST(ImportSequence, BadLineLeavesTheRepositoryUnchanged) {
  Work w;
  fs::path session = w.dir / "session";
  fs::create_directories(session);
  fs::copy_file(test::boxship(0), session / "0000.obj");
  fs::copy_file(test::boxship(1), session / "0001.obj");
  {
    std::ofstream out(session / "steps.jsonl");
    out << R"({"op":"primitive_cube_add","tag":"topo_c","snapshot":"0000.obj","camera":[1,2,3],"selection":[]})" "\n";
    out << R"({"op":"extrude","tag":"topo_a","snapshot":"0001.obj","camera":[1,2,3],"selection":[-4]})" "\n";
  }
  fs::path work = w.dir / "work";
  fs::create_directories(work);
  Repository repo = Repository::in_memory(work);
  try {
    import_sequence(repo, options(session));
    FAIL() << "accepted a negative selection";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::BadInput);
    EXPECT_NE(std::string(e.what()).find("steps.jsonl:2"), std::string::npos) << e.what();
  }
  RepoTransaction t(repo, false);
  EXPECT_FALSE(t.refs.resolve("HEAD"));
}

TEST(ImportSequence, ToABranchLeavesHeadIndexAndWorkTreeAlone) {
  Work w;
  Repository repo = Repository::in_memory(w.dir);
  fs::path root = test::shared_data() / "workflows" / "scout-task";
  auto o = options(root / "artist0");
  o.path = "ship.obj";
  o.branch = "artist0";
  auto a = import_sequence(repo, o);
  o.dir = root / "artist1";
  o.branch = "artist1";
  auto b = import_sequence(repo, o);  // the same path again: nothing of the first is in the way
  EXPECT_FALSE(fs::exists(w.dir / "ship.obj"));
  {
    RepoTransaction t(repo, false);
    EXPECT_FALSE(t.refs.resolve("HEAD"));
    EXPECT_FALSE(t.index.get("ship.obj"));
    EXPECT_EQ(t.refs.resolve("refs/heads/artist0"), a.commits.back());
    EXPECT_EQ(t.refs.resolve("refs/heads/artist1"), b.commits.back());
    // Each a root commit of its own: workflows need not share history.
    EXPECT_TRUE(t.store.commit(a.commits.front()).parents.empty());
    EXPECT_TRUE(t.store.commit(b.commits.front()).parents.empty());
  }
  EXPECT_EQ(mesh_history(repo, "ship.obj", "artist1").size(), b.mesh_commits);
  // Onto a start: the first commit's parent is that start.
  o.dir = root / "artist2";
  o.branch = "artist2";
  o.onto = "artist0~" + std::to_string(a.commits.size() - 1);  // artist0's root commit... which has the path
  try {
    import_sequence(repo, o);
    FAIL() << "imported over a start that already has the path";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Refused) << e.what();
  }
  o.path = "other.obj";
  auto c = import_sequence(repo, o);
  {
    RepoTransaction t(repo, false);
    EXPECT_EQ(t.store.commit(c.commits.front()).parents, std::vector<objects::ObjectId>{a.commits.front()});
  }
  // An existing branch is refused, and leaves the repository as it was.
  o.dir = root / "artist3";
  try {
    import_sequence(repo, o);
    FAIL() << "replaced an existing branch";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::AlreadyExists);
  }
  RepoTransaction t(repo, false);
  EXPECT_EQ(t.refs.resolve("refs/heads/artist2"), c.commits.back());
  EXPECT_TRUE(fsck(repo).problems.empty());
}

TEST(PathSummary, EveryDisplayedLevelRebuildsTheFinalMeshFromTheRepository) {
  Work w;
  Repository repo = Repository::in_memory(w.dir);
  auto r = import_sequence(repo, options(test::shared_data() / "workflows/scout-task/artist2"));
  auto s = summarize_path(repo, r.path);
  auto final_keys = objects::face_keys(test::load_mesh(w.dir / r.path));
  std::map<std::pair<uint64_t, uint64_t>, int> want;
  for (const auto& k : final_keys) ++want[{k.low, k.high}];
  for (size_t n : core::depgraph::displayed_levels(s.commits.size())) {
    std::map<std::pair<uint64_t, uint64_t>, int> have;
    for (const auto& step : s.level(n)) {
      auto st = s.stats(step);
      for (uint32_t f : st.deleted) {
        const auto& src = s.faces.source[f];
        const auto& key = (src.added ? s.deltas[src.delta].added : s.deltas[src.delta].deleted).keys[src.face];
        ASSERT_GT((have[std::make_pair(key.low, key.high)]--), 0) << "level " << n << " deletes a face not yet there";
      }
      for (uint32_t f : st.added) {
        const auto& key = s.deltas[s.faces.source[f].delta].added.keys[s.faces.source[f].face];
        ++have[std::make_pair(key.low, key.high)];
      }
    }
    std::erase_if(have, [](const auto& kv) { return kv.second == 0; });
    EXPECT_EQ(have, want) << "level " << n;
  }
}

TEST(OperationHistory, MeshFlowCountsNeverRiseAndLevelsCoverTheKeptOperations) {
  for (const char* session : {"boxship", "scout-task/artist4"}) {
    Work w;
    Repository repo = Repository::in_memory(w.dir);
    auto r = import_sequence(repo, options(test::shared_data() / "workflows" / session));
    auto h = operation_history(repo, r.path);
    ASSERT_EQ(h.ops.size(), r.operations);
    auto levels = core::meshflow::cluster_levels(h.ops);
    ASSERT_EQ(levels.size(), 11u);
    EXPECT_EQ(levels[0].size(), h.ops.size());
    std::vector<uint32_t> kept;
    for (const auto& c : levels[1]) kept.insert(kept.end(), c.ops.begin(), c.ops.end());
    EXPECT_LT(kept.size(), h.ops.size()) << "the sessions have undos";
    for (size_t l = 1; l < levels.size(); ++l) {
      EXPECT_LE(levels[l].size(), levels[l - 1].size()) << session << " level " << l;
      std::vector<uint32_t> flat;
      for (const auto& c : levels[l]) flat.insert(flat.end(), c.ops.begin(), c.ops.end());
      EXPECT_EQ(flat, kept) << session << " level " << l << " is not the kept operations in order";
    }
    EXPECT_LT(levels[10].size(), levels[2].size() / 3);
  }
}

}  // namespace
}  // namespace mvcs::vcs
