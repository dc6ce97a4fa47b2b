#include "vcs/history/RenameDetection.h"

#include <algorithm>

#include "objects/MeshRecords.h"

namespace mvcs::vcs {

namespace {
bool key_less(const objects::RecordKey& a, const objects::RecordKey& b) {
  return a.high != b.high ? a.high < b.high : a.low < b.low;
}
}  // namespace

double shared_face_fraction(const core::Mesh& a, const core::Mesh& b) {
  size_t n = std::max(a.face_count(), b.face_count());
  if (n == 0) return 0;
  auto ka = objects::face_keys(a), kb = objects::face_keys(b);
  std::sort(ka.begin(), ka.end(), key_less);
  std::sort(kb.begin(), kb.end(), key_less);
  size_t shared = 0;
  for (size_t i = 0, j = 0; i < ka.size() && j < kb.size();) {
    if (key_less(ka[i], kb[j])) ++i;
    else if (key_less(kb[j], ka[i])) ++j;
    else { ++shared; ++i; ++j; }
  }
  return double(shared) / double(n);
}

std::optional<std::string> rename_source(MeshChain& chain, const FlatTree& parent, const FlatTree& child,
                                         const std::string& path, const RenameOptions& o) {
  auto target = child.find(path);
  if (target == child.end() || parent.count(path)) return std::nullopt;
  std::vector<std::string> candidates;
  for (const auto& [p, e] : parent) {
    if (child.count(p)) continue;
    if (e.kind == target->second.kind && e.content == target->second.content) return p;
    if (e.kind == objects::EntryKind::Mesh && target->second.kind == objects::EntryKind::Mesh) candidates.push_back(p);
  }
  std::optional<std::string> best;
  double best_fraction = 0;
  if (candidates.empty()) return best;
  auto mesh = chain.load(target->second.id);
  for (const std::string& p : candidates) {
    auto old = chain.load(parent.at(p).id);
    double f = shared_face_fraction(*old, *mesh);
    if (f >= o.min_shared && f > best_fraction) {
      best_fraction = f;
      best = p;
    }
  }
  return best;
}

}  // namespace mvcs::vcs
