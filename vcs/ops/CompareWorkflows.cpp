#include "vcs/ops/CompareWorkflows.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>

#include "core/MeshCheck.h"
#include "core/crosscomp/Touching.h"
#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "vcs/ops/StoredMatches.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/store/FlatTree.h"
#include "vcs/worktree/WorkFile.h"

namespace mvcs::vcs {
namespace {

using core::crosscomp::Comparison;
using core::crosscomp::CrossCompOptions;

constexpr std::string_view kCachePrefix = "compare/";
// In every cache key and entry: a new number whenever the labels or the distances are
// computed differently, so that no result of an older algorithm is read back.
constexpr std::string_view kCacheMagic = "mvcs crosscomp 4";

std::string operation_of(const objects::Commit& c) {
  if (!c.operations.empty()) return c.operations.back().op + " (" + c.operations.back().tag + ")";
  return c.message.substr(0, c.message.find('\n'));
}

// One workflow's commits with the path's entry in each, oldest first.
struct Chain {
  ComparedWorkflow workflow;
  std::vector<FileEntry> entries;
};

Chain gather(RepoTransaction& t, const std::string& ref, const std::string& path) {
  Chain out;
  out.workflow.ref = ref;
  std::optional<objects::ObjectId> cur = resolve_commit(t.store, t.refs, ref);
  while (cur) {
    objects::Commit c = t.store.commit(*cur);
    FlatTree tree = read_commit_files(t.store, *cur);
    auto it = tree.find(path);
    if (it == tree.end()) break;
    if (it->second.kind != objects::EntryKind::Mesh)
      throw Error(ErrorCode::BadInput, "'" + path + "' is not a mesh in " + ref + " (commit " + cur->hex() + ")");
    out.workflow.commits.push_back(*cur);
    out.workflow.operations.push_back(operation_of(c));
    out.entries.push_back(it->second);
    cur = c.parents.empty() ? std::nullopt : std::optional(c.parents[0]);
  }
  if (out.workflow.commits.empty()) throw Error(ErrorCode::NotFound, "'" + ref + "' has no '" + path + "'");
  std::reverse(out.workflow.commits.begin(), out.workflow.commits.end());
  std::reverse(out.workflow.operations.begin(), out.workflow.operations.end());
  std::reverse(out.entries.begin(), out.entries.end());
  return out;
}

// The reference tip's only mesh, for a comparison given no path.
std::string only_mesh(RepoTransaction& t, const std::string& ref) {
  std::string found;
  for (const auto& [p, e] : read_commit_files(t.store, resolve_commit(t.store, t.refs, ref)))
    if (e.kind == objects::EntryKind::Mesh) {
      if (!found.empty()) throw Error(ErrorCode::BadInput, "'" + ref + "' has several meshes: name one with --path");
      found = p;
    }
  if (found.empty()) throw Error(ErrorCode::NotFound, "'" + ref + "' has no mesh");
  return found;
}

std::vector<Chain> gather_all(RepoTransaction& t, const std::vector<std::string>& refs, std::string& path) {
  if (refs.size() < 2)
    throw Error(ErrorCode::BadInput, "compare needs two or more workflows (the reference first), got " +
                                         std::to_string(refs.size()));
  if (path.empty()) path = only_mesh(t, refs[0]);
  if (!is_mesh_path(path)) throw Error(ErrorCode::BadInput, "'" + path + "' is not a mesh path (.obj .ply .off .stl)");
  std::vector<Chain> chains;
  for (const auto& r : refs) chains.push_back(gather(t, r, path));
  return chains;
}

// Everything the result depends on, as text (threads excepted).
std::string cache_key(const std::string& path, const std::vector<Chain>& chains, const CrossCompOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << kCacheMagic << '\n' << path << '\n';
  for (const auto& c : chains) {
    for (const auto& id : c.workflow.commits) s << id.hex() << ' ';
    s << '\n';
  }
  s << compare_options_text(o);
  return std::string(kCachePrefix) + objects::sha256(s.str()).hex();
}

std::string encode(const Comparison& c) {
  objects::ByteWriter w;
  w.str(kCacheMagic);
  w.varint(c.labels.global);
  w.varint(c.labels.local);
  w.varint(c.labels.label.size());
  for (const auto& wf : c.labels.label) {
    w.varint(wf.size());
    for (const auto& snap : wf) {
      w.varint(snap.size());
      for (uint32_t l : snap) w.varint(l);
    }
  }
  const size_t n = c.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) w.f64_bits(c.at(i, j));
  return w.take();
}

// The cached comparison if it fits these workflows, else nullopt.
std::optional<Comparison> decode(std::string_view bytes, const std::vector<Chain>& chains) {
  try {
    objects::ByteReader r(bytes, "compare cache");
    if (r.str() != kCacheMagic) return std::nullopt;
    Comparison c;
    c.labels.global = r.varint();
    c.labels.local = r.varint();
    const uint64_t labels = c.labels.global + c.labels.local;
    if (r.varint() != chains.size()) return std::nullopt;
    c.first.push_back(0);
    for (const auto& chain : chains) {
      if (r.varint() != chain.workflow.commits.size()) return std::nullopt;
      auto& wf = c.labels.label.emplace_back();
      for (size_t s = 0; s < chain.workflow.commits.size(); ++s) {
        auto& snap = wf.emplace_back(r.count(bytes.size()));
        for (uint32_t& l : snap) {
          uint64_t v = r.varint();
          if (v >= labels) return std::nullopt;
          l = static_cast<uint32_t>(v);
        }
      }
      c.first.push_back(c.first.back() + wf.size());
    }
    const size_t n = c.size();
    if (r.remaining() != n * (n - 1) / 2 * 8) return std::nullopt;
    c.distance.assign(n * n, 0.0);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) c.distance[i * n + j] = c.distance[j * n + i] = r.f64_bits();
    r.expect_done();
    return c;
  } catch (const objects::CorruptObject&) {
    return std::nullopt;
  }
}

// The meshes, each version loaded once (a commit that kept the mesh repeats it); `keep`
// owns them.
std::vector<core::crosscomp::Workflow> load_meshes(RepoTransaction& t, const std::vector<Chain>& chains,
                                                   const std::string& path,
                                                   std::vector<std::shared_ptr<const core::Mesh>>& keep,
                                                   Progress* progress = nullptr) {
  std::vector<core::crosscomp::Workflow> workflows;
  uint64_t total = 0, done = 0;
  for (const auto& c : chains) total += c.entries.size();
  ProgressScope scope(progress, "Loading snapshots", total);
  for (const auto& c : chains) {
    auto& wf = workflows.emplace_back();
    for (size_t s = 0; s < c.entries.size(); ++s, scope.advance(++done)) {
      if (s && c.entries[s].id == c.entries[s - 1].id) {
        wf.snapshots.push_back(wf.snapshots.back());
        continue;
      }
      auto mesh = t.chain.load(c.entries[s].id);
      if (std::string p = core::mesh_problem(*mesh); !p.empty())
        throw Error(ErrorCode::BadInput, "'" + path + "' in commit " + c.workflow.commits[s].hex() + ": " + p);
      wf.snapshots.push_back(mesh.get());
      keep.push_back(std::move(mesh));
    }
  }
  return workflows;
}

void find_touching(WorkflowComparison& out, const std::vector<core::crosscomp::Workflow>& workflows,
                   const CompareOptions::Region& region) {
  out.touching_radius = region.radius.value_or(core::crosscomp::default_touch_radius(workflows));
  out.touching = core::crosscomp::touching_snapshots(workflows, out.result.labels, region.point, out.touching_radius);
}

// The core's stages as the command's progress: one Progress operation per stage.
class StagedProgress final : public core::crosscomp::CompareProgress {
 public:
  explicit StagedProgress(Progress* p) : p_(p) {}
  ~StagedProgress() override {
    if (started_) p_->finish();
  }
  void stage(std::string_view what, uint64_t total) override {
    if (!p_) return;
    if (started_) p_->finish();
    p_->start(what, total);
    started_ = true;
  }
  void advance(uint64_t done) override {
    if (started_) p_->advance(done);
  }

 private:
  Progress* p_;
  bool started_ = false;
};

}  // namespace

WorkflowComparison compare_workflows(Repository& repo, const CompareOptions& o, Progress* progress) {
  WorkflowComparison out;
  out.path = o.path;
  RepoTransaction t(repo, o.use_cache);
  std::vector<Chain> chains = gather_all(t, o.refs, out.path);
  for (const auto& c : chains) out.workflows.push_back(c.workflow);
  const std::string key = cache_key(out.path, chains, o.crosscomp);
  if (o.use_cache)
    if (auto id_hex = t.txn->get(Table::State, key))
      if (auto id = objects::ObjectId::from_hex(*id_hex))
        if (auto stored = t.store.get(*id))
          if (auto cached = decode(stored->bytes, chains)) {
            out.result = std::move(*cached);
            out.from_cache = true;
            if (o.touching) {
              std::vector<std::shared_ptr<const core::Mesh>> keep;
              find_touching(out, load_meshes(t, chains, out.path, keep), *o.touching);
            }
            return out;
          }
  std::vector<std::shared_ptr<const core::Mesh>> keep;
  auto workflows = load_meshes(t, chains, out.path, keep, progress);
  std::vector<std::vector<objects::ObjectId>> meshes;
  for (const auto& c : chains) {
    auto& m = meshes.emplace_back();
    for (const auto& e : c.entries) m.push_back(e.id);
  }
  StoredMatches stored(t, std::move(meshes), compare_options_text(o.crosscomp));
  StagedProgress stages(progress);
  out.result = core::crosscomp::compare_workflows(workflows, o.crosscomp, o.use_cache ? &stored : nullptr, &stages);
  out.matchings_reused = stored.found();
  out.matchings_computed = stored.kept();
  if (o.touching) find_touching(out, workflows, *o.touching);
  if (o.use_cache) {
    objects::ObjectId id = t.store.put(objects::ObjectType::Blob, encode(out.result));
    t.txn->put(Table::State, key, id.hex());
    t.commit();
  }
  return out;
}

}  // namespace mvcs::vcs
