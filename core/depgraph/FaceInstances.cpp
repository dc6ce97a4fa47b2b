#include "core/depgraph/FaceInstances.h"

#include <unordered_map>

#include "core/geometry/Polygon.h"

namespace mvcs::core::depgraph {

namespace {

struct KeyHash {
  size_t operator()(const FaceKey& k) const { return size_t(k.low ^ (k.high * 0x9E3779B97F4A7C15ull)); }
};

}  // namespace

FaceInstances resolve_faces(const std::vector<Delta>& deltas) {
  FaceInstances fi;
  size_t total = 0;
  for (const auto& d : deltas) total += d.added.size() + d.deleted.size();
  fi.creator.reserve(total);
  fi.deleter.reserve(total);
  fi.area.reserve(total);
  fi.source.reserve(total);
  fi.added.resize(deltas.size());
  fi.deleted.resize(deltas.size());
  // Live instances per key; a vector because duplicate faces exist.
  std::unordered_map<FaceKey, std::vector<uint32_t>, KeyHash> live;
  live.reserve(total);
  auto make = [&](uint32_t creator, uint32_t deleter, const DeltaFaces& faces, uint32_t d, bool added, uint32_t f) {
    uint32_t id = uint32_t(fi.creator.size());
    fi.creator.push_back(creator);
    fi.deleter.push_back(deleter);
    fi.area.push_back(geometry::area(faces.face(f)));
    fi.source.push_back({d, added, f});
    return id;
  };
  for (uint32_t d = 0; d < deltas.size(); ++d) {
    const auto& del = deltas[d].deleted;
    for (uint32_t f = 0; f < del.size(); ++f) {
      auto it = live.find(del.keys[f]);
      uint32_t id;
      if (it != live.end() && !it->second.empty()) {
        id = it->second.back();
        it->second.pop_back();
        fi.deleter[id] = d;
      } else {
        id = make(kNoDelta, d, del, d, false, f);
      }
      fi.deleted[d].push_back(id);
    }
    const auto& add = deltas[d].added;
    for (uint32_t f = 0; f < add.size(); ++f) {
      uint32_t id = make(d, kNoDelta, add, d, true, f);
      live[add.keys[f]].push_back(id);
      fi.added[d].push_back(id);
    }
  }
  return fi;
}

}  // namespace mvcs::core::depgraph
