// Test support: 3DFlow deltas straight from a folder of snapshots, by the thesis's rule
// (ch. 3.4.1): a face is its corners' exact positions from the least corner on, so
// faces that stay put are unchanged and all others are deleted or added. Snapshots equal
// to the one before are no delta (check_summary.py's rule).
#pragma once

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/depgraph/Delta.h"
#include "tests/SharedData.h"

namespace mvcs::test {

namespace dg = core::depgraph;

struct Face {
  std::vector<std::array<double, 3>> corners;  // rotated so the least comes first
  bool operator<(const Face& o) const { return corners < o.corners; }
  bool operator==(const Face& o) const { return corners == o.corners; }
};

inline dg::FaceKey key_of(const Face& f) {
  // FNV-1a over the corner bits, twice with different seeds: distinct faces, distinct keys.
  uint64_t a = 1469598103934665603ull, b = 0x9E3779B97F4A7C15ull;
  for (const auto& c : f.corners)
    for (double v : c) {
      uint64_t bits;
      std::memcpy(&bits, &v, 8);
      for (int k = 0; k < 8; ++k) {
        uint8_t byte = uint8_t(bits >> (8 * k));
        a = (a ^ byte) * 1099511628211ull;
        b = (b ^ byte) * 0x100000001B3ull + 0x7F4A7C15;
      }
    }
  return {a, b ^ f.corners.size()};
}

inline std::multiset<Face> faces_of(const core::Mesh& m) {
  std::multiset<Face> out;
  for (size_t f = 0; f < m.face_count(); ++f) {
    Face face;
    for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) {
      const double* p = &m.positions[3 * size_t(m.corner_vertices[c])];
      face.corners.push_back({p[0], p[1], p[2]});
    }
    std::rotate(face.corners.begin(), std::min_element(face.corners.begin(), face.corners.end()), face.corners.end());
    out.insert(std::move(face));
  }
  return out;
}

inline void append(dg::DeltaFaces& d, const Face& f) {
  d.keys.push_back(key_of(f));
  d.corners.insert(d.corners.end(), f.corners.begin(), f.corners.end());
  d.offsets.push_back(uint32_t(d.corners.size()));
}

struct Sequence {
  std::vector<dg::Delta> deltas;
  std::vector<std::multiset<Face>> versions;  // the mesh after each delta
};

// Snapshots `first`..`last` (inclusive) of a workflow folder, every `stride`-th.
inline Sequence delta_sequence(const std::string& workflow, int first, int last, int stride = 1) {
  Sequence s;
  std::string prev_bytes;
  std::multiset<Face> prev;
  for (int i = first; i <= last; i += stride) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.obj", i);
    auto p = shared_data() / "workflows" / workflow / name;
    if (!std::filesystem::exists(p)) break;
    std::string bytes = read_file(p);
    if (bytes == prev_bytes) continue;
    prev_bytes = bytes;
    auto cur = faces_of(load_mesh(p));
    dg::Delta d;
    std::multiset<Face> gone, come;
    std::set_difference(prev.begin(), prev.end(), cur.begin(), cur.end(), std::inserter(gone, gone.end()));
    std::set_difference(cur.begin(), cur.end(), prev.begin(), prev.end(), std::inserter(come, come.end()));
    if (gone.empty() && come.empty()) continue;
    for (const auto& f : gone) append(d.deleted, f);
    for (const auto& f : come) append(d.added, f);
    s.deltas.push_back(std::move(d));
    s.versions.push_back(cur);
    prev = std::move(cur);
  }
  return s;
}

}  // namespace mvcs::test
