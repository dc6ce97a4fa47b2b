#include "commands/MeshDiffFormat.h"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace mvcs::commands {
namespace {

std::string plural(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

template <class List>
void index_array(JsonWriter& w, std::string_view key, const List& list) {
  w.key(key).begin_array();
  for (auto i : list) w.value(static_cast<uint64_t>(i));
  w.end_array();
}

template <class Pairs>
void pair_array(JsonWriter& w, std::string_view key, const Pairs& pairs) {
  w.key(key).begin_array();
  for (const auto& [x, y] : pairs) w.begin_array().value(uint64_t(x)).value(uint64_t(y)).end_array();
  w.end_array();
}

std::string axis_name(const core::geometry::Vec3& axis) {
  static const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(axis[k]) - 1) < 1e-9) return std::string(axis[k] < 0 ? "-" : "") + names[k];
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", axis[0], axis[1], axis[2]);
  return buf;
}

}  // namespace

std::string transform_summary(const core::matching::Alignment& al) {
  if (al.whole) return "whole mesh " + transform_reading(al.transforms[0].transform);
  std::string s;
  for (const auto& t : al.transforms) {
    if (!s.empty()) s += "; ";
    s += plural(t.parts, "part", "parts") + " (" + plural(t.vertices, "vertex", "vertices") + ") " +
         transform_reading(t.transform);
  }
  return s;
}

namespace {

void write_transform(JsonWriter& w, const core::geometry::Similarity& s) {
  w.key("matrix").begin_array();
  for (double x : s.matrix()) w.value(x);
  w.end_array();
  w.field("reading", transform_reading(s));
}

}  // namespace

std::string ascii(std::string s) {
  for (auto [from, to] : {std::pair<std::string, std::string>{"\u00b0", " deg"}, {"\u00d7", "x"}})
    for (size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, from.size(), to);
  return s;
}

std::string transform_reading(const core::geometry::Similarity& s) {
  const auto r = core::geometry::read_similarity(s);
  std::vector<std::string> parts;
  if (r.mirror_axis >= 0) parts.push_back(std::string("mirrored in ") + "xyz"[r.mirror_axis]);
  if (r.degrees > 1e-6) parts.push_back("turned " + short_number(r.degrees) + "\u00b0 about " + axis_name(r.axis));
  if (std::abs(r.scale - 1) > 1e-9) parts.push_back("scaled \u00d7" + short_number(r.scale));
  if (parts.empty()) {
    // Round-off of a coordinate the move left alone reads as 0, not 6.94e-18.
    auto coordinate = [&](int k) {
      double t = r.translation[k];
      return short_number(std::abs(t) <= 1e-12 * core::geometry::norm(r.translation) ? 0.0 : t);
    };
    parts.push_back("moved by (" + coordinate(0) + ", " + coordinate(1) + ", " + coordinate(2) + ")");
  }
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::string mesh_diff_summary(const std::string& path, const core::matching::MeshDiff& d) {
  if (d.unchanged()) return path + ": unchanged";
  std::string s = path + ": ";
  if (!d.alignment.empty()) {
    s += transform_summary(d.alignment);
    if (d.no_edits()) return s + "; otherwise unchanged";
    s += "; then ";
  }
  s += "+" + plural(d.faces_added.size(), "face", "faces") + ", -" +
                  plural(d.faces_deleted.size(), "face", "faces");
  if (!d.vertices_moved.empty())
    s += ", " + plural(d.vertices_moved.size(), "vertex", "vertices") + " moved (max " + short_number(d.max_move) + ")";
  if (!d.vertices_added.empty() || !d.vertices_deleted.empty())
    s += ", +" + std::to_string(d.vertices_added.size()) + "/-" + std::to_string(d.vertices_deleted.size()) +
         " vertices";
  if (!d.vertices_attributes_changed.empty())
    s += ", " + plural(d.vertices_attributes_changed.size(), "vertex", "vertices") + " with new attributes";
  if (!d.faces_attributes_changed.empty())
    s += ", " + plural(d.faces_attributes_changed.size(), "face", "faces") + " with new attributes";
  s += ", " + plural(d.regions, "region", "regions");
  return s;
}

void write_mesh_diff_fields(JsonWriter& w, const core::matching::MeshDiff& d) {
  w.key("a").begin_object().field("vertices", uint64_t(d.a_vertices)).field("faces", uint64_t(d.a_faces)).end_object();
  w.key("b").begin_object().field("vertices", uint64_t(d.b_vertices)).field("faces", uint64_t(d.b_faces)).end_object();
  pair_array(w, "vertex_matches", d.vertex_matches);
  pair_array(w, "face_matches", d.face_matches);
  index_array(w, "vertices_added", d.vertices_added);
  index_array(w, "vertices_deleted", d.vertices_deleted);
  w.key("vertices_moved").begin_array();
  for (const auto& m : d.vertices_moved)
    w.begin_array().value(uint64_t(m.a)).value(uint64_t(m.b)).value(m.distance).end_array();
  w.end_array();
  pair_array(w, "vertices_attributes_changed", d.vertices_attributes_changed);
  index_array(w, "faces_added", d.faces_added);
  index_array(w, "faces_deleted", d.faces_deleted);
  pair_array(w, "faces_attributes_changed", d.faces_attributes_changed);
  w.field("regions", uint64_t(d.regions));
  if (d.alignment.empty()) {
    w.key("transform").null();
  } else {
    w.key("transform").begin_object().field("whole", d.alignment.whole);
    if (d.alignment.whole) write_transform(w, d.alignment.transforms[0].transform);
    w.key("parts").begin_array();
    for (const auto& t : d.alignment.transforms) {
      w.begin_object();
      write_transform(w, t.transform);
      w.field("parts", uint64_t(t.parts)).field("vertices", uint64_t(t.vertices)).field("coverage", t.coverage);
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.key("cost")
      .begin_object()
      .field("unmatched", d.cost.unmatched)
      .field("geometric", d.cost.geometric)
      .field("adjacency", d.cost.adjacency)
      .field("total", d.cost.total)
      .end_object();
}

}  // namespace mvcs::commands
