// OBJ text helpers for tests of conflicted files (mvcs-conflict-N-ours / -theirs groups):
// what an artist's deleting one side looks like, and the geometry left afterwards.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace mvcs::test {

// The OBJ without the face lines in any group mvcs-conflict-N-SIDE.
inline std::string without_side(const std::string& obj, const std::string& side) {
  std::istringstream in(obj);
  std::string line, out, group;
  const std::string suffix = "-" + side;
  while (std::getline(in, line)) {
    if (line.rfind("g", 0) == 0 && (line.size() == 1 || line[1] == ' ')) group = line.size() > 2 ? line.substr(2) : "";
    const bool in_side = group.rfind("mvcs-conflict-", 0) == 0 && group.size() > suffix.size() &&
                         group.compare(group.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (line.rfind("f ", 0) == 0 && in_side) continue;
    out += line + "\n";
  }
  return out;
}

// An OBJ's `v` lines and its faces' vertex indices (0-based), nothing else.
struct ObjGeometry {
  std::vector<std::string> vertex_lines;
  std::vector<std::vector<size_t>> faces;
};
inline ObjGeometry obj_geometry(const std::string& obj) {
  ObjGeometry g;
  std::istringstream in(obj);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string key;
    l >> key;
    if (key == "v") {
      g.vertex_lines.push_back(line);
    } else if (key == "f") {
      g.faces.emplace_back();
      for (std::string t; l >> t;) g.faces.back().push_back(std::stoul(t.substr(0, t.find('/'))) - 1);
    }
  }
  return g;
}

// Positions and faces only, without the vertices no face uses (what an artist's tool
// drops with the faces they delete).
inline std::string used_geometry(const std::string& obj) {
  ObjGeometry g = obj_geometry(obj);
  std::vector<size_t> id(g.vertex_lines.size(), 0);
  std::string out;
  size_t next = 0;
  for (auto& face : g.faces)
    for (size_t& c : face) {
      if (!id[c]) {
        id[c] = ++next;
        out += g.vertex_lines[c] + "\n";
      }
      c = id[c];
    }
  for (const auto& face : g.faces) {
    out += "f";
    for (size_t c : face) out += " " + std::to_string(c);
    out += "\n";
  }
  return out;
}

}  // namespace mvcs::test
