#include "core/merge/ConflictSides.h"

#include <array>
#include <charconv>
#include <cstring>
#include <map>
#include <unordered_map>

#include "core/geometry/MeshBuilder.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::merge {
namespace {

constexpr std::string_view kPrefix = "mvcs-conflict-";

struct PositionKey {
  std::array<uint64_t, 3> bits;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return std::hash<uint64_t>()(k.bits[0] * 0x9E3779B97F4A7C15ull ^ k.bits[1] * 0xC2B2AE3D27D4EB4Full ^ k.bits[2]);
  }
};
PositionKey key_of(const Mesh& m, uint32_t v) {
  PositionKey k;
  std::memcpy(k.bits.data(), &m.positions[3 * size_t(v)], sizeof k.bits);
  return k;
}

// Puts faces in the groups `group_of` names (empty: keep theirs), keeping core/Mesh.h's
// state invariants: a face after a named one without a group of its own gets the bare
// `g` (the empty name) so that it does not fall into the conflict's group, and `names`
// is rebuilt in order of first use.
void regroup(Mesh& m, const std::vector<std::string>& group_of) {
  const size_t nf = m.face_count();
  std::vector<std::string> raw = m.names;
  std::unordered_map<std::string, uint32_t> id;
  for (uint32_t i = 0; i < raw.size(); ++i) id.try_emplace(raw[i], i);
  auto intern = [&](const std::string& name) {
    auto [it, fresh] = id.try_emplace(name, uint32_t(raw.size()));
    if (fresh) raw.push_back(name);
    return it->second;
  };
  if (m.face_groups.empty()) m.face_groups.assign(nf, kNone);
  bool named = false;
  for (size_t f = 0; f < nf; ++f) {
    if (!group_of[f].empty()) m.face_groups[f] = intern(group_of[f]);
    else if (named && m.face_groups[f] == kNone) m.face_groups[f] = intern("");
    named = named || m.face_groups[f] != kNone;
  }
  std::vector<uint32_t> renumber(raw.size(), kNone);
  m.names.clear();
  auto use = [&](uint32_t& r) {
    if (r == kNone) return;
    if (renumber[r] == kNone) {
      renumber[r] = uint32_t(m.names.size());
      m.names.push_back(raw[r]);
    }
    r = renumber[r];
  };
  for (size_t f = 0; f < nf; ++f)
    for (std::vector<uint32_t>* states : {&m.face_objects, &m.face_groups, &m.face_materials})
      if (!states->empty()) use((*states)[f]);
  for (Polyline& p : m.polylines) {
    use(p.object);
    use(p.group);
    use(p.material);
  }
}

}  // namespace

std::string conflict_group_name(uint32_t number, Side side) {
  return std::string(kPrefix) + std::to_string(number) + (side == Side::Ours ? "-ours" : "-theirs");
}

BothSides with_both_sides(const MergeResult& result, const Mesh& ours, const Mesh& theirs,
                          const std::vector<bool>& shown) {
  auto is_shown = [&](uint32_t n) { return n && (n > shown.size() || shown[n - 1]); };
  const Mesh& merged = result.mesh;
  geometry::MeshBuilder b(merged);
  std::unordered_map<PositionKey, uint32_t, PositionHash> at;
  for (uint32_t v = 0; v < merged.vertex_count(); ++v) at.try_emplace(key_of(merged, v), v);
  std::vector<std::string> appended_groups;
  std::vector<uint32_t> corners;
  // Each shown conflict as one block at the end: the taken side's faces, then the other's.
  for (const MergeConflict& c : result.conflicts) {
    if (!is_shown(c.number)) continue;
    for (uint32_t f = 0; f < merged.face_count(); ++f) {
      if (result.labels.merged_conflicts[f] != c.number) continue;
      b.remove_face(f);
      corners.assign(merged.corner_vertices.begin() + merged.face_offsets[f],
                     merged.corner_vertices.begin() + merged.face_offsets[f + 1]);
      b.add_face(merged, f, corners);
      appended_groups.push_back(conflict_group_name(c.number, c.taken));
    }
    const Side other = c.taken == Side::Ours ? Side::Theirs : Side::Ours;
    const Mesh& m = other == Side::Ours ? ours : theirs;
    const std::vector<uint32_t>& conflicts =
        other == Side::Ours ? result.labels.ours_conflicts : result.labels.theirs_conflicts;
    std::vector<uint32_t> own(m.vertex_count(), kNone);
    for (uint32_t g = 0; g < m.face_count(); ++g) {
      if (conflicts[g] != c.number) continue;
      corners.clear();
      for (uint32_t k = m.face_offsets[g]; k < m.face_offsets[g + 1]; ++k) {
        const uint32_t w = m.corner_vertices[k];
        if (own[w] == kNone) {
          auto it = at.find(key_of(m, w));
          own[w] = it != at.end() ? it->second : b.add_vertex(m, w);
        }
        corners.push_back(own[w]);
      }
      b.add_face(m, g, corners);
      appended_groups.push_back(conflict_group_name(c.number, other));
    }
  }
  BothSides out{b.finish(), result.from_ours};  // no vertex removed: merged indices stay
  // Ours' faces moved into a conflict block are new records for the layout.
  for (uint32_t& f : out.from_ours.faces)
    if (f != kNone) f = b.result_face(f);
  std::vector<std::string> group_of(out.mesh.face_count() - appended_groups.size());
  group_of.insert(group_of.end(), appended_groups.begin(), appended_groups.end());
  regroup(out.mesh, group_of);
  return out;
}

Mesh conflict_region(const MergeResult& result, const Mesh& side_mesh, Side side, uint32_t number) {
  const std::vector<uint32_t>& conflicts =
      side == Side::Ours ? result.labels.ours_conflicts : result.labels.theirs_conflicts;
  geometry::MeshBuilder b(side_mesh);
  for (uint32_t g = 0; g < side_mesh.face_count(); ++g)
    if (conflicts[g] != number) b.remove_face(g);
  return b.finish(geometry::MeshBuilder::Compaction::FirstUse);
}

std::vector<ConflictGroup> conflict_groups(const Mesh& mesh) {
  std::map<uint32_t, ConflictGroup> found;
  std::vector<std::pair<uint32_t, Side>> of_name(mesh.names.size(), {0, Side::Ours});
  for (size_t i = 0; i < mesh.names.size(); ++i) {
    std::string_view name = mesh.names[i];
    if (name.substr(0, kPrefix.size()) != kPrefix) continue;
    name.remove_prefix(kPrefix.size());
    uint32_t n = 0;
    auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), n);
    std::string_view rest(end, name.data() + name.size() - end);
    if (ec != std::errc() || n == 0 || (rest != "-ours" && rest != "-theirs")) continue;
    of_name[i] = {n, rest == "-ours" ? Side::Ours : Side::Theirs};
  }
  for (uint32_t g : mesh.face_groups) {
    if (g == kNone || of_name[g].first == 0) continue;
    ConflictGroup& c = found[of_name[g].first];
    c.number = of_name[g].first;
    ++(of_name[g].second == Side::Ours ? c.ours_faces : c.theirs_faces);
  }
  std::vector<ConflictGroup> out;
  for (const auto& [n, c] : found) out.push_back(c);
  return out;
}

}  // namespace mvcs::core::merge
