// Step 0 of the merge (core/merge/MeshMerge.h): bringing the three meshes into one frame
// when a side turned, rescaled, mirrored or moved the whole mesh.
#include "core/geometry/SimilarityAgreement.h"
#include "core/matching/Alignment.h"
#include "core/merge/MergeSteps.h"
#include "core/merge/MeshMerge.h"

namespace mvcs::core::merge {
namespace {

using distance::MeshGraph;
using geometry::Similarity;
using matching::AlignOptions;
using matching::Alignment;

std::optional<Similarity> whole_transform(const Alignment& a) {
  if (!a.whole) return std::nullopt;
  return a.transforms[0].transform;
}

// `side` carried by s, each position that lands within round-off of a vertex of `frame`
// taking that vertex's exact position.
Mesh carried(const MeshGraph& side, const MeshGraph& frame, const Similarity& s, const AlignOptions& o) {
  Alignment a;
  a.transforms.push_back({s, 1, side.vertex_count(), 1});
  a.vertex_transform.assign(side.vertex_count(), 0);
  a.whole = true;
  return matching::aligned_mesh(side, frame, a, o);
}

// Whether two transforms of base agree (within the inlier tolerance) on base's box.
bool alike(const Similarity& x, const Similarity& y, const Mesh& base, const MeshGraph& frame, const AlignOptions& o) {
  geometry::Box box, fbox;
  for (uint32_t v = 0; v < base.vertex_count(); ++v)
    if (geometry::is_finite(geometry::position(base, v))) box.add(geometry::position(base, v));
  for (uint32_t v = 0; v < frame.vertex_count(); ++v)
    if (geometry::is_finite(frame.position(v))) fbox.add(frame.position(v));
  return geometry::agree_on(x, y, box, o.inlier_tolerance * fbox.diagonal());
}

}  // namespace

MergeResult merge_meshes(const Mesh& base, const Mesh& ours, const Mesh& theirs, const MergeOptions& options) {
  const AlignOptions& align = options.match.align;
  const MeshGraph gb = distance::build_mesh_graph(base);
  auto [go, gt] = distance::build_mesh_graphs(ours, theirs, options.match.threads);
  std::optional<Similarity> so, st;
  if (align.enabled) {
    so = whole_transform(matching::find_alignment(gb, go, align));
    st = whole_transform(matching::find_alignment(gb, gt, align));
  }
  auto finish = [&](MergeResult r) {
    r.ours_transform = so;
    r.theirs_transform = st;
    return r;
  };
  if ((!so && !st) || (so && st && !alike(*so, *st, base, go, align)))
    return finish(detail::merge_in_one_frame(gb, go, gt, options));
  if (so) {
    // Into ours' frame: base carried by ours' transform; theirs carried too, or (when it
    // made the same transform) only settled onto ours' exact positions.
    const Mesh base2 = carried(gb, go, *so, align);
    const Mesh theirs2 = carried(gt, go, st ? Similarity{} : *so, align);
    auto [gb2, gt2] = distance::build_mesh_graphs(base2, theirs2, options.match.threads);
    return finish(detail::merge_in_one_frame(gb2, go, gt2, options));
  }
  const Mesh base2 = carried(gb, gt, *st, align), ours2 = carried(go, gt, *st, align);
  auto [gb2, go2] = distance::build_mesh_graphs(base2, ours2, options.match.threads);
  return finish(detail::merge_in_one_frame(gb2, go2, gt, options));
}

}  // namespace mvcs::core::merge
