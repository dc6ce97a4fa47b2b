// A mesh as minimal OBJ text (positions at full precision and faces, nothing else), with
// some faces left out: how tests write versions of a shared mesh with faces deleted.
#pragma once

#include <cstdio>
#include <set>
#include <string>

#include "core/Mesh.h"

namespace mvcs::test {

inline std::string obj_text(const core::Mesh& m, const std::set<size_t>& drop_faces = {}) {
  std::string text;
  char buf[128];
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    text += buf;
  }
  for (size_t f = 0; f < m.face_count(); ++f) {
    if (drop_faces.count(f)) continue;
    text += "f";
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) text += " " + std::to_string(m.corner_vertices[k] + 1);
    text += "\n";
  }
  return text;
}

}  // namespace mvcs::test
