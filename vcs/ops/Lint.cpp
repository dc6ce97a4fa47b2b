#include "vcs/ops/Lint.h"

#include <algorithm>
#include <set>

#include "core/MeshFile.h"
#include "core/ParseError.h"

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
namespace {

void check_mesh(FileLint& f, const core::Mesh& mesh, const core::LintOptions& o) {
  f.faces = mesh.face_count();
  f.vertices = mesh.vertex_count();
  f.report = core::lint_mesh(mesh, o);
  f.rejected = core::halfedge::halfedge_rejected_faces(mesh);
}

}  // namespace

std::vector<FileLint> lint(Repository& repo, const std::vector<std::string>& given, const LintOptions& o) {
  RepoTransaction t(repo, false);
  auto index = t.index.all();
  FlatTree head = o.changed_only ? read_commit_files(t.store, t.refs.resolve(kHead)) : FlatTree{};
  std::vector<std::string> specs = given.empty() ? std::vector<std::string>{""} : given;
  std::set<std::string> paths;
  for (const std::string& spec : specs) {
    size_t before = paths.size();
    for (const auto& [p, e] : index) {
      if (!path_matches(p, spec) || e.kind != objects::EntryKind::Mesh) continue;
      if (o.changed_only) {
        auto h = head.find(p);
        if (h != head.end() && h->second.id == e.id) continue;
      }
      paths.insert(p);
    }
    if (!o.cached && !spec.empty())
      for (const std::string& f : list_work_files(repo.work_tree(), spec))
        if (is_mesh_path(f)) paths.insert(f);
    bool any = paths.size() > before;
    if (!any && !spec.empty() && !o.changed_only)
      throw Error(ErrorCode::NotFound, "pathspec '" + spec + "' names no " + (o.cached ? "staged " : "") + "mesh");
  }
  std::vector<FileLint> out;
  for (const std::string& p : paths) {
    FileLint f;
    f.path = p;
    std::shared_ptr<const core::Mesh> mesh;
    if (o.cached) {
      mesh = t.chain.load(index.at(p).id);
    } else {
      FileStat st;
      bool exec;
      if (!stat_file(repo.work_tree() / p, st, exec)) continue;  // tracked but deleted: nothing to lint
      try {
        WorkFile w = read_work_file(repo.work_tree(), p);
        mesh = std::make_shared<const core::Mesh>(std::move(*w.mesh));
      } catch (const Error& e) {
        if (e.code() != ErrorCode::BadInput) throw;
        f.unreadable = e.what();
        out.push_back(std::move(f));
        continue;
      }
    }
    check_mesh(f, *mesh, o.mesh);
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<FileLint> lint_files(const std::vector<std::filesystem::path>& given, const core::LintOptions& o) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const fs::path& p : given) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> below;
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && is_mesh_path(e.path().filename().string())) below.push_back(e.path());
      if (below.empty()) throw Error(ErrorCode::NotFound, "'" + p.string() + "' holds no mesh file");
      std::sort(below.begin(), below.end());
      files.insert(files.end(), below.begin(), below.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      throw Error(ErrorCode::NotFound, "'" + p.string() + "' does not exist");
    }
  }
  std::vector<FileLint> out;
  for (const fs::path& p : files) {
    FileLint f;
    f.path = p.string();
    try {
      check_mesh(f, core::load_mesh_file(p), o);
    } catch (const core::ParseError& e) {
      f.unreadable = e.what();
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace mvcs::vcs
