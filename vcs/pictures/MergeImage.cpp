#include "vcs/pictures/MergeImage.h"

#include "core/render/ThreeWayPicture.h"
#include "vcs/base/Error.h"
#include "vcs/history/ReadMeshAt.h"
#include "vcs/pictures/PictureTitle.h"

namespace mvcs::vcs {

namespace {

// The mesh at `path` in `commit`, or at the path it was renamed from.
std::shared_ptr<const core::Mesh> read_either(Repository& repo, const objects::ObjectId& commit, const PathMerge& p) {
  try {
    return read_mesh_at(repo, commit, p.path);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::NotFound || !p.renamed_from) throw;
    return read_mesh_at(repo, commit, *p.renamed_from);
  }
}

}  // namespace

MergeImage merge_image(Repository& repo, const MergeResult& result, const std::optional<std::string>& path,
                       const MergeOptions& options, const core::render::RenderOptions& render) {
  std::vector<const PathMerge*> both;
  for (const PathMerge& p : result.paths) {
    bool mesh_merge = p.how == PathMerge::How::MeshMerged;
    if (p.how == PathMerge::How::Unmerged)
      for (const auto& u : result.unmerged) mesh_merge |= u.path == p.path && u.kind == UnmergedPath::Kind::Mesh;
    if (mesh_merge) both.push_back(&p);
  }
  if (!result.base || !result.old_head || both.empty())
    throw Error(ErrorCode::NotFound, "no mesh was changed on both sides, so there is no three-way picture");
  const PathMerge* chosen = both.front();
  if (path) {
    chosen = nullptr;
    for (const PathMerge* p : both)
      if (p->path == *path) chosen = p;
    if (!chosen) throw Error(ErrorCode::NotFound, "'" + *path + "' is not a mesh this merge changed on both sides");
  }
  MergeImage out;
  out.path = chosen->path;
  for (const PathMerge* p : both)
    if (p != chosen) out.others.push_back(p->path);
  auto base = read_either(repo, *result.base, *chosen);
  auto ours = read_either(repo, *result.old_head, *chosen);
  auto theirs = read_either(repo, result.theirs, *chosen);
  core::merge::MergeResult merged = core::merge::merge_meshes(*base, *ours, *theirs, mesh_merge_options(repo, options));
  core::render::RenderOptions titled = render;
  titled.title = {"merge of " + printable_line(chosen->path, 80) + ", " + core::render::view_name(render.view) +
                      ", base " + result.base->short_hex(7),
                  "ours " + commit_label(repo, *result.old_head), "theirs " + commit_label(repo, result.theirs)};
  out.image = core::render::render_three_way(*base, *ours, *theirs, merged, titled);
  return out;
}

}  // namespace mvcs::vcs
