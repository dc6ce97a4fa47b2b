#include "objects/DeltaChain.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/MeshCheck.h"
#include "objects/CorruptObject.h"
#include "objects/MeshRecordCodec.h"
#include "objects/RecordCopy.h"

namespace mvcs::objects {
using core::kNone;
using core::Mesh;

namespace {

// `length` records of the result taken from [start, start+length) of a source: level 0 is
// the base mesh, level s >= 1 the new records of the s-th delta. While one delta's table
// is read, kBelow marks records copied from the version below it.
constexpr uint32_t kBelow = UINT32_MAX;
struct Piece {
  uint32_t length = 0, level = 0, start = 0;
};

void push(std::vector<Piece>& out, Piece p) {
  if (p.length == 0) return;
  if (!out.empty()) {
    Piece& b = out.back();
    if (b.level == p.level && uint64_t(b.start) + b.length == p.start) {
      b.length += p.length;
      return;
    }
  }
  out.push_back(p);
}

std::vector<Piece> own_pieces(const std::vector<Run>& runs, uint32_t level, uint64_t below, uint64_t added,
                              const char* what) {
  std::vector<Piece> out;
  out.reserve(runs.size());
  uint64_t next = 0;
  for (const Run& r : runs) {
    if (r.added) {
      if (next + r.length > added) throw CorruptObject(std::string("mesh delta: too few new ") + what);
      push(out, {r.length, level, uint32_t(next)});
      next += r.length;
    } else {
      if (uint64_t(r.parent_start) + r.length > below)
        throw CorruptObject(std::string("mesh delta: copies ") + what + " the base does not have");
      push(out, {r.length, kBelow, r.parent_start});
    }
  }
  return out;
}

// A delta's faces: its copy runs are split where an override face takes the place of
// the copied one.
std::vector<Piece> face_pieces(const MeshDelta& d, uint32_t level, uint64_t below) {
  const uint64_t new_count = runs_added(d.face_runs);
  if (new_count + d.override_faces.size() != d.added.face_count())
    throw CorruptObject("mesh delta: face records do not match its runs");
  std::vector<Piece> out;
  out.reserve(d.face_runs.size() + 2 * d.override_faces.size());
  uint64_t next_new = 0, c = 0;  // c: child index of the run's first face
  size_t next_override = 0;
  for (const Run& r : d.face_runs) {
    if (r.added) {
      push(out, {r.length, level, uint32_t(next_new)});
      next_new += r.length;
      c += r.length;
      continue;
    }
    if (uint64_t(r.parent_start) + r.length > below) throw CorruptObject("mesh delta: copies faces the base does not have");
    uint64_t done = 0;
    while (done < r.length) {
      uint64_t stop = r.length;
      if (next_override < d.override_faces.size() && d.override_faces[next_override] < c + r.length) {
        if (d.override_faces[next_override] < c + done) throw CorruptObject("mesh delta: override faces out of order");
        stop = d.override_faces[next_override] - c;
      }
      push(out, {uint32_t(stop - done), kBelow, uint32_t(r.parent_start + done)});
      done = stop;
      if (done < r.length) {
        push(out, {1, level, uint32_t(new_count + next_override++)});
        ++done;
      }
    }
    c += r.length;
  }
  if (next_override != d.override_faces.size()) throw CorruptObject("mesh delta: stray override");
  return out;
}

// `upper` (one delta's pieces) with each stretch it copies from the version below replaced
// by the pieces that version is made of.
std::vector<Piece> compose(const std::vector<Piece>& upper, const std::vector<Piece>& lower) {
  std::vector<uint64_t> ends(lower.size());
  uint64_t at = 0;
  for (size_t k = 0; k < lower.size(); ++k) ends[k] = at += lower[k].length;
  std::vector<Piece> out;
  out.reserve(upper.size() + lower.size());
  for (const Piece& p : upper) {
    if (p.level != kBelow) {
      push(out, p);
      continue;
    }
    uint64_t pos = p.start, stop = uint64_t(p.start) + p.length;  // in range: checked by own_pieces
    size_t k = size_t(std::upper_bound(ends.begin(), ends.end(), pos) - ends.begin());
    for (; pos < stop; ++k) {
      uint64_t begin = ends[k] - lower[k].length, take = std::min(stop, ends[k]) - pos;
      push(out, {uint32_t(take), lower[k].level, uint32_t(lower[k].start + (pos - begin))});
      pos += take;
    }
  }
  return out;
}

bool copies(const std::vector<Run>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const Run& r) { return !r.added; });
}

// Every table of the result as pieces of its sources, and what each level looks like.
struct Composed {
  std::vector<Piece> vertices, texcoords, normals, faces;
  std::vector<TableCounts> counts;  // per level: its table sizes
  std::vector<uint8_t> fields;      // per level: the fields its face records carry
};

std::vector<Piece> whole(uint64_t count) {
  std::vector<Piece> out;
  push(out, {uint32_t(count), 0, 0});
  return out;
}

Composed compose_tables(const Mesh& base, std::span<const MeshDelta* const> deltas) {
  Composed c;
  TableCounts below{base.vertex_count(), base.texcoord_count(), base.normal_count(), base.face_count(), 0, 0};
  c.counts.push_back(below);
  c.fields.push_back(MeshRecordCodec::fields_of(base));
  c.vertices = whole(below.vertices);
  c.texcoords = whole(below.texcoords);
  c.normals = whole(below.normals);
  c.faces = whole(below.faces);
  const Mesh* schema = &base;  // the version below's header
  for (uint32_t s = 1; s <= deltas.size(); ++s) {
    const MeshDelta& d = *deltas[s - 1];
    const Mesh& a = d.added;
    if (d.parent.vertices != below.vertices || d.parent.texcoords != below.texcoords ||
        d.parent.normals != below.normals || d.parent.faces != below.faces)
      throw CorruptObject("mesh delta: the base mesh has other table sizes than the delta expects");
    if (copies(d.vertex_runs) && !same_schema(schema->vertex_columns, a.vertex_columns))
      throw CorruptObject("mesh delta: copies vertices across a schema change");
    if (copies(d.texcoord_runs) && schema->texcoord_dim != a.texcoord_dim)
      throw CorruptObject("mesh delta: copies texcoords across a dimension change");
    if (copies(d.face_runs) && !same_schema(schema->face_columns, a.face_columns))
      throw CorruptObject("mesh delta: copies faces across a schema change");
    c.vertices = compose(own_pieces(d.vertex_runs, s, below.vertices, a.vertex_count(), "vertices"), c.vertices);
    c.texcoords =
        compose(own_pieces(d.texcoord_runs, s, below.texcoords, a.texcoord_count(), "texcoords"), c.texcoords);
    c.normals = compose(own_pieces(d.normal_runs, s, below.normals, a.normal_count(), "normals"), c.normals);
    c.faces = compose(face_pieces(d, s, below.faces), c.faces);
    below = {runs_total(d.vertex_runs), runs_total(d.texcoord_runs), runs_total(d.normal_runs),
             runs_total(d.face_runs), 0, 0};
    c.counts.push_back(below);
    c.fields.push_back(d.child_fields);
    schema = &a;
  }
  return c;
}

// One level's indices (vertices, texcoords, normals, names) -> the result's, kNone for a
// record that does not reach the result. Empty vectors with `identity` for the result.
struct IndexMaps {
  bool identity = true;
  std::vector<uint32_t> vertices, texcoords, normals, names;

  FaceMaps face_maps(uint8_t source_fields, bool keep_dropped) const {
    if (identity) return FaceMaps{nullptr, nullptr, nullptr, nullptr, source_fields, keep_dropped};
    return FaceMaps{&vertices, &texcoords, &normals, &names, source_fields, keep_dropped};
  }
};

// parent_to_child() of `runs` (the first copy wins, as apply_delta() maps faces), then
// followed through `upper` unless it is the identity, into `out` (reused: a pass per
// level is most of a chain step's cost).
void pull_back(const std::vector<Run>& runs, uint64_t below, const std::vector<uint32_t>& upper, bool identity,
               std::vector<uint32_t>& out) {
  out.assign(below, kNone);
  uint32_t c = 0;
  for (const Run& r : runs) {
    if (!r.added) {
      uint32_t* to = out.data() + r.parent_start;
      for (uint32_t i = 0; i < r.length; ++i) to[i] = to[i] == kNone ? c + i : to[i];
    }
    c += r.length;
  }
  if (!identity)
    for (uint32_t& i : out)
      if (i != kNone) i = i < upper.size() ? upper[i] : kNone;
}

// Turns `maps` (of delta d's version) into the maps of the version below d; `spare`'s
// buffers are reused. Names are matched by their text, as each version has its own table.
void pull_back(IndexMaps& maps, const MeshDelta& d, const TableCounts& below, const std::vector<std::string>& below_names,
               IndexMaps& spare) {
  pull_back(d.vertex_runs, below.vertices, maps.vertices, maps.identity, spare.vertices);
  pull_back(d.texcoord_runs, below.texcoords, maps.texcoords, maps.identity, spare.texcoords);
  pull_back(d.normal_runs, below.normals, maps.normals, maps.identity, spare.normals);
  std::unordered_map<std::string_view, uint32_t> names;
  for (uint32_t i = 0; i < d.added.names.size(); ++i) names.emplace(d.added.names[i], i);
  spare.names.assign(below_names.size(), kNone);
  for (uint32_t i = 0; i < below_names.size(); ++i)
    if (auto it = names.find(below_names[i]); it != names.end())
      spare.names[i] = maps.identity ? it->second : maps.names[it->second];
  spare.identity = false;
  std::swap(maps, spare);
}

}  // namespace

Mesh apply_chain(const Mesh* base_or_null, std::span<const MeshDelta* const> deltas) {
  static const Mesh kEmpty;
  const Mesh& base = base_or_null ? *base_or_null : kEmpty;
  if (deltas.empty()) return base;
  const uint32_t n = uint32_t(deltas.size());
  const Composed c = compose_tables(base, deltas);
  auto source = [&](uint32_t level) -> const Mesh& { return level == 0 ? base : deltas[level - 1]->added; };
  const uint8_t fields = c.fields[n];

  // Faces of levels below the result carry indices of their own version: translate the
  // few new faces of each such delta to the result's indices while walking down the chain
  // (the maps of one level at a time), and keep the base's maps for the copy below.
  std::vector<bool> used(n + 1, false);
  uint32_t lowest = n;
  for (const Piece& p : c.faces) {
    used[p.level] = true;
    lowest = std::min(lowest, p.level);
  }
  std::vector<Mesh> translated(n + 1);
  IndexMaps maps, spare;
  uint8_t alive = 0xFF;  // the fields every version from this level up to the result's carries
  for (uint32_t s = n; s >= 1 && s >= lowest; --s) {
    if (s < n) alive &= c.fields[s];
    const Mesh& a = deltas[s - 1]->added;
    if (used[s] && s < n) {
      translated[s] = header_of(a);
      append_faces(translated[s], a, 0, uint32_t(a.face_count()), maps.face_maps(alive, true), fields);
    }
    if (s > lowest) pull_back(maps, *deltas[s - 1], c.counts[s - 1], source(s - 1).names, spare);
  }
  alive &= c.fields[0];  // read only when the base has faces in the result

  Mesh child = header_of(deltas[n - 1]->added);
  child.positions.reserve(3 * c.counts[n].vertices);
  for (const Piece& p : c.vertices) append_vertices(child, source(p.level), p.start, p.length);
  const size_t dim = child.texcoord_dim;
  for (const Piece& p : c.texcoords) {
    const auto& from = source(p.level).texcoords;
    child.texcoords.insert(child.texcoords.end(), from.begin() + p.start * dim, from.begin() + (p.start + p.length) * dim);
  }
  for (const Piece& p : c.normals) {
    const auto& from = source(p.level).normals;
    child.normals.insert(child.normals.end(), from.begin() + size_t(p.start) * 3,
                         from.begin() + (size_t(p.start) + p.length) * 3);
  }
  size_t corners = 0;
  for (const Piece& p : c.faces) {
    const Mesh& m = source(p.level);
    corners += m.face_offsets[p.start + p.length] - m.face_offsets[p.start];
  }
  child.face_offsets.reserve(c.counts[n].faces + 1);
  child.corner_vertices.reserve(corners);
  for (const Piece& p : c.faces) {
    if (p.level == n) append_faces(child, source(n), p.start, p.length, {}, fields);
    else if (p.level > 0) append_faces(child, translated[p.level], p.start, p.length, {}, fields);
    else append_faces(child, base, p.start, p.length, maps.face_maps(alive, false), fields);
  }
  if (std::string problem = core::mesh_problem(child); !problem.empty())
    throw CorruptObject("mesh delta: rebuilt mesh is invalid: " + problem);
  return child;
}

}  // namespace mvcs::objects
