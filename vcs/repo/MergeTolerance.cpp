#include "vcs/repo/MergeTolerance.h"

#include <cmath>
#include <string>

#include "core/merge/MeshMerge.h"
#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

core::matching::AttributeTolerance merge_tolerance(const Config& config) {
  core::matching::AttributeTolerance t = core::merge::MergeOptions{}.tolerance;
  auto read = [&](const char* key, double& out) {
    auto v = config.get(key);
    if (!v) return;
    size_t used = 0;
    double x = -1;
    try {
      x = std::stod(*v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v->size() || !std::isfinite(x) || x < 0)
      throw Error(ErrorCode::BadInput, config.file().string() + ": " + key + " = '" + *v +
                                           "' is not a number >= 0 (an absolute tolerance per component)");
    out = x;
  };
  read("merge.normaltolerance", t.normal);
  read("merge.uvtolerance", t.texcoord);
  return t;
}

core::matching::AttributeTolerance merge_tolerance_at(const std::filesystem::path& start) {
  std::filesystem::path store;
  try {
    store = Repository::find_store(start);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::NotARepository) throw;
    return core::merge::MergeOptions{}.tolerance;
  }
  return merge_tolerance(Config::load(store / "config"));
}

}  // namespace mvcs::vcs
