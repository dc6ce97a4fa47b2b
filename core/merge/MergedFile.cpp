#include "core/merge/MergedFile.h"

#include "core/MeshFile.h"
#include "core/layout/AdaptLayout.h"

namespace mvcs::core::merge {

MergedFile merged_file(const Mesh& merged, const OursInMerged& from_ours, const Mesh& ours,
                       const layout::FileLayout& ours_layout) {
  std::optional<layout::FileLayout> adapted;
  if (merged.format == ours.format && merged.encoding == ours.encoding)
    adapted = layout::adapt_layout(ours_layout, ours, merged, {from_ours.vertices, from_ours.faces});
  if (adapted && !adapted->empty()) {
    std::string bytes = write_mesh(merged, *adapted, layout::LayoutFit::Adapted);
    bool reads_back = false;
    try {
      reads_back = read_mesh(bytes, merged.format, "merged") == merged;
    } catch (const ParseError&) {
    }
    if (reads_back) {
      layout::FileLayout own = extract_layout(bytes, merged);
      return {std::move(bytes), std::move(own)};
    }
  }
  return {write_mesh(merged), {}};
}

}  // namespace mvcs::core::merge
