#include "vcs/history/Diff.h"

#include <map>
#include <set>

#include "vcs/base/Error.h"
#include "vcs/history/RenameDetection.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/MergeTolerance.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkFile.h"

namespace mvcs::vcs {
namespace {

// A side as path -> (entry, and for work files the parsed file when it had to be read).
struct SideFiles {
  FlatTree entries;
  std::map<std::string, WorkFile> work;      // work files that differ from their entry
  std::map<std::string, std::string> broken;  // work meshes that do not parse
};

SideFiles stored_side(RepoTransaction& t, const DiffSide& side) {
  SideFiles s;
  if (side.kind == DiffSide::Kind::Index)
    s.entries = staged_files(t.index.all());
  else if (side.kind != DiffSide::Kind::Empty)
    s.entries = read_commit_files(t.store, resolve_commit(t.store, t.refs, side.revision));
  return s;
}

// The work tree over the tracked paths: a file whose stat data vouches for its index
// entry keeps that entry; anything else is read.
SideFiles work_side(Repository& repo, RepoTransaction& t, const std::vector<std::string>& paths, Progress* progress) {
  SideFiles s;
  auto index = t.index.all();
  ProgressScope bar(progress, "Reading work tree", index.size());
  uint64_t done = 0;
  for (const auto& [path, e] : index) {
    bar.advance(++done);
    if (!path_matches_any(path, paths)) continue;
    std::optional<WorkFile> loaded;
    WorkState w = compare_work_file(repo.work_tree(), path, e, &loaded);
    if (w == WorkState::Deleted) continue;
    if (w == WorkState::Unchanged) {
      s.entries[path] = file_entry(e);
      continue;
    }
    if (!loaded) {
      try {
        loaded = read_work_file(repo.work_tree(), path);
      } catch (const Error& err) {
        if (err.code() != ErrorCode::BadInput) throw;
        s.broken[path] = err.what();
        s.entries[path] = FileEntry{e.kind, e.executable, objects::ObjectId{}, objects::ObjectId{}};
        continue;
      }
    }
    s.entries[path] = FileEntry{loaded->kind, loaded->executable, loaded->content, loaded->content};
    s.work.emplace(path, std::move(*loaded));
  }
  return s;
}

DiffFile load_file(RepoTransaction& t, const SideFiles& side, const std::string& path) {
  DiffFile f;
  const FileEntry& e = side.entries.at(path);
  f.content = e.content;
  if (auto w = side.work.find(path); w != side.work.end()) {
    f.mesh = w->second.mesh.has_value();
    if (f.mesh)
      f.mesh_data = std::make_shared<const core::Mesh>(*w->second.mesh);
    else
      f.bytes = w->second.bytes;
    return f;
  }
  f.mesh = e.kind == objects::EntryKind::Mesh;
  if (f.mesh) {
    f.mesh_data = t.chain.load(e.id);
  } else {
    f.bytes = t.store.read(e.id, objects::ObjectType::Blob).bytes;
  }
  return f;
}

// Whether the two sides' files at `path` have the same bytes. A work file read from
// disk knows its bytes' hash; a stored version is compared through its chain.
bool same_bytes(RepoTransaction& t, const SideFiles& a, const SideFiles& b, const std::string& path) {
  auto work_id = [&](const SideFiles& s) -> std::optional<objects::ObjectId> {
    auto w = s.work.find(path);
    return w == s.work.end() ? std::nullopt : std::optional(w->second.file);
  };
  std::optional<objects::ObjectId> wa = work_id(a), wb = work_id(b);
  const FileEntry &ea = a.entries.at(path), &eb = b.entries.at(path);
  if (!wa && !wb) return t.chain.same_bytes(ea.id, eb.id);
  objects::ObjectId ia = wa ? *wa : file_id(t.chain.file_bytes(ea.id));
  objects::ObjectId ib = wb ? *wb : file_id(t.chain.file_bytes(eb.id));
  return ia == ib;
}

// All faces added (or deleted) when only one side is a mesh.
core::matching::MeshDiff one_sided(const core::Mesh* a, const core::Mesh* b) {
  core::matching::MeshDiff d;
  if (a) {
    d.a_vertices = a->vertex_count();
    d.a_faces = a->face_count();
    for (uint32_t v = 0; v < d.a_vertices; ++v) d.vertices_deleted.push_back(v);
    for (uint32_t f = 0; f < d.a_faces; ++f) d.faces_deleted.push_back(f);
  }
  if (b) {
    d.b_vertices = b->vertex_count();
    d.b_faces = b->face_count();
    for (uint32_t v = 0; v < d.b_vertices; ++v) d.vertices_added.push_back(v);
    for (uint32_t f = 0; f < d.b_faces; ++f) d.faces_added.push_back(f);
  }
  d.regions = (d.a_faces || d.b_faces) ? 1 : 0;
  d.cost.unmatched = d.cost.total = double(d.a_vertices + d.a_faces + d.b_vertices + d.b_faces);
  return d;
}

// Each added path renamed from a deleted one becomes one Renamed diff (both listed).
void pair_renames(RepoTransaction& t, const FlatTree& a, const FlatTree& b, std::vector<PathDiff>& out) {
  std::map<std::string, size_t> deleted;
  for (size_t i = 0; i < out.size(); ++i)
    if (out[i].kind == PathChange::Kind::Deleted && out[i].unreadable.empty()) deleted.emplace(out[i].path, i);
  if (deleted.empty()) return;
  std::set<size_t> taken;
  for (PathDiff& d : out) {
    if (d.kind != PathChange::Kind::Added || !d.unreadable.empty()) continue;
    std::optional<std::string> from = rename_source(t.chain, a, b, d.path);
    auto it = from ? deleted.find(*from) : deleted.end();
    if (it == deleted.end() || !taken.insert(it->second).second) continue;
    d.kind = PathChange::Kind::Renamed;
    d.from = *from;
    d.old_file = std::move(out[it->second].old_file);
    const FileEntry &ea = a.at(*from), &eb = b.at(d.path);
    if (ea.kind == objects::EntryKind::Mesh && eb.kind == ea.kind && ea.content == eb.content &&
        !t.chain.same_bytes(ea.id, eb.id))
      d.same_mesh = same_mesh_kind(*d.old_file->mesh_data, *d.new_file->mesh_data);
  }
  size_t i = 0;
  std::erase_if(out, [&](const PathDiff&) { return taken.count(i++) > 0; });
}

}  // namespace

std::vector<PathDiff> diff(Repository& repo, const DiffRequest& request, Progress* progress) {
  std::vector<PathDiff> out;
  {
    RepoTransaction t(repo, false);
    auto side = [&](const DiffSide& s) {
      return s.kind == DiffSide::Kind::WorkTree ? work_side(repo, t, request.paths, progress) : stored_side(t, s);
    };
    SideFiles old_side = side(request.old_side), new_side = side(request.new_side);
    if (!request.paths.empty()) {
      for (const auto& p : request.paths) {
        bool found = false;
        for (const auto* s : {&old_side.entries, &new_side.entries})
          for (const auto& [path, e] : *s) found |= path_matches(path, p);
        if (!found) throw Error(ErrorCode::NotFound, "pathspec '" + p + "' did not match any tracked file");
      }
    }
    std::map<std::string, int> paths;
    for (const auto& [p, e] : old_side.entries) paths[p] |= 1;
    for (const auto& [p, e] : new_side.entries) paths[p] |= 2;
    for (const auto& [path, sides] : paths) {
      if (!path_matches_any(path, request.paths)) continue;
      PathDiff d;
      d.path = path;
      if (sides == 3) {
        const FileEntry &a = old_side.entries.at(path), &b = new_side.entries.at(path);
        bool broken = old_side.broken.count(path) || new_side.broken.count(path);
        if (!broken && a.kind == b.kind && a.content == b.content) {
          if (a.kind != objects::EntryKind::Mesh || same_bytes(t, old_side, new_side, path)) continue;
          d.old_file = load_file(t, old_side, path);
          d.new_file = load_file(t, new_side, path);
          d.same_mesh = same_mesh_kind(*d.old_file->mesh_data, *d.new_file->mesh_data);
          d.kind = PathChange::Kind::Modified;
          out.push_back(std::move(d));
          continue;
        }
        d.kind = PathChange::Kind::Modified;
      } else {
        d.kind = sides == 1 ? PathChange::Kind::Deleted : PathChange::Kind::Added;
      }
      if (auto it = new_side.broken.find(path); it != new_side.broken.end()) {
        d.unreadable = it->second;
        if (sides & 1) d.old_file = load_file(t, old_side, path);
        out.push_back(std::move(d));
        continue;
      }
      if (sides & 1) d.old_file = load_file(t, old_side, path);
      if (sides & 2) d.new_file = load_file(t, new_side, path);
      out.push_back(std::move(d));
    }
    if (request.old_side.kind != DiffSide::Kind::WorkTree && request.new_side.kind != DiffSide::Kind::WorkTree)
      pair_renames(t, old_side.entries, new_side.entries, out);
  }
  // Matching runs after the read transaction is closed: it needs only the meshes.
  const core::matching::DiffOptions options{merge_tolerance(repo.config()), request.ignore_attributes};
  ProgressScope bar(progress, "Matching meshes", out.size());
  uint64_t done = 0;
  std::vector<PathDiff> listed;
  for (PathDiff& d : out) {
    bar.advance(++done);
    if (!d.unreadable.empty()) {
      listed.push_back(std::move(d));
      continue;
    }
    const core::Mesh* a = d.old_file && d.old_file->mesh ? d.old_file->mesh_data.get() : nullptr;
    const core::Mesh* b = d.new_file && d.new_file->mesh ? d.new_file->mesh_data.get() : nullptr;
    if (a && b) {
      d.mesh_diff = core::matching::diff_meshes(*a, *b, request.matching, options);
      if (request.ignore_attributes && d.mesh_diff->unchanged()) continue;
      const bool identical = d.old_file->content == d.new_file->content;  // a rename: set above
      if (d.same_mesh == SameMesh::No && d.mesh_diff->unchanged() && !identical) d.same_mesh = same_mesh_kind(*a, *b);
    } else if (a || b)
      d.mesh_diff = one_sided(a, b);
    listed.push_back(std::move(d));
  }
  return listed;
}

}  // namespace mvcs::vcs
