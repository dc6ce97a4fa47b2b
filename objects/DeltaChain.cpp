#include "objects/DeltaChain.h"

#include <algorithm>
#include <iterator>
#include <map>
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
// In first_copies()' pieces: records of a delta that copy what an earlier one copied
// already, which its indices do not pull back through.
constexpr uint32_t kGone = UINT32_MAX - 1;
struct Piece {
  uint32_t length = 0, level = 0, start = 0;
};

void push(std::vector<Piece>& out, Piece p) {
  if (p.length == 0) return;
  if (!out.empty()) {
    Piece& b = out.back();
    if (b.level == p.level && (p.level == kGone || uint64_t(b.start) + b.length == p.start)) {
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

// The pieces `own` (per level, oldest first; each copies from the one below it, the
// first copies nothing) compose to. Pairwise, so a long chain costs its pieces times the
// log of its length rather than times its length.
std::vector<Piece> compose_levels(std::span<const std::vector<Piece>> own) {
  if (own.size() == 1) return own[0];
  const size_t mid = own.size() / 2;
  return compose(compose_levels(own.subspan(mid)), compose_levels(own.first(mid)));
}

// Every table of the result as pieces of its sources, and what each level looks like.
struct Composed {
  std::vector<Piece> vertices, texcoords, normals, faces;
  // Per level: its own pieces of each indexed table (the base's: all of it, at level 0).
  std::vector<std::vector<Piece>> own_vertices, own_texcoords, own_normals;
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
  c.own_vertices.push_back(whole(below.vertices));
  c.own_texcoords.push_back(whole(below.texcoords));
  c.own_normals.push_back(whole(below.normals));
  std::vector<std::vector<Piece>> own_faces{whole(below.faces)};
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
    c.own_vertices.push_back(own_pieces(d.vertex_runs, s, below.vertices, a.vertex_count(), "vertices"));
    c.own_texcoords.push_back(own_pieces(d.texcoord_runs, s, below.texcoords, a.texcoord_count(), "texcoords"));
    c.own_normals.push_back(own_pieces(d.normal_runs, s, below.normals, a.normal_count(), "normals"));
    own_faces.push_back(face_pieces(d, s, below.faces));
    below = {runs_total(d.vertex_runs), runs_total(d.texcoord_runs), runs_total(d.normal_runs),
             runs_total(d.face_runs), 0, 0};
    c.counts.push_back(below);
    c.fields.push_back(d.child_fields);
    schema = &a;
  }
  c.vertices = compose_levels(c.own_vertices);
  c.texcoords = compose_levels(c.own_texcoords);
  c.normals = compose_levels(c.own_normals);
  c.faces = compose_levels(own_faces);
  return c;
}

// Whether `runs` copy each record of the version below at most once.
bool copies_once(const std::vector<Run>& runs) {
  std::vector<std::pair<uint64_t, uint64_t>> spans;  // [start, end) in the version below
  for (const Run& r : runs)
    if (!r.added && r.length) spans.emplace_back(r.parent_start, uint64_t(r.parent_start) + r.length);
  if (!std::is_sorted(spans.begin(), spans.end())) std::sort(spans.begin(), spans.end());
  for (size_t i = 1; i < spans.size(); ++i)
    if (spans[i].first < spans[i - 1].second) return false;
  return true;
}

// `own` (one delta's pieces of a table) with each copy of a record of the version below
// but the first, in the order of the delta's records, turned into a record from
// elsewhere: what the delta's indices are pulled back through, as apply_delta() maps a
// copied face to the first copy of its vertex.
std::vector<Piece> first_copies(const std::vector<Piece>& own) {
  std::map<uint64_t, uint64_t> taken;  // [start, end) of the version below, copied already, disjoint
  std::vector<Piece> out;
  for (const Piece& p : own) {
    if (p.level != kBelow) {
      push(out, p);
      continue;
    }
    const uint64_t stop = uint64_t(p.start) + p.length;
    uint64_t pos = p.start;
    auto it = taken.upper_bound(pos);
    if (it != taken.begin() && std::prev(it)->second > pos) --it;
    for (; pos < stop; ++it) {
      const uint64_t free_until = it == taken.end() ? stop : std::min(stop, std::max(pos, it->first));
      if (free_until > pos) push(out, {uint32_t(free_until - pos), kBelow, uint32_t(pos)});
      pos = free_until;
      if (pos == stop) break;
      const uint64_t copied_until = std::min(stop, it->second);
      push(out, {uint32_t(copied_until - pos), kGone, 0});
      pos = copied_until;
    }
    uint64_t start = p.start, end = stop;  // taken += [start, end), merged with what it touches
    auto first = taken.lower_bound(start);
    if (first != taken.begin() && std::prev(first)->second >= start) --first;
    auto last = first;
    for (; last != taken.end() && last->first <= end; ++last) {
      start = std::min(start, last->first);
      end = std::max(end, last->second);
    }
    taken.erase(first, last);
    taken.emplace(start, end);
  }
  return out;
}

// Where the records of one indexed table of the version being walked (from the result
// down to the base) go in the result, kNone for those that do not reach it.
//
// Kept as stretches (the version's records [from, from+length) are the result's [to,
// to+length)), sorted by `from` and disjoint, and stepped down through each delta's
// first copies (first_copies()) at the cost of the stretches and the delta's runs, not
// of the table. A version's faces are translated through an array filled only where
// they point; the base's faces, which are most of the result, through a whole one.
class Reach {
 public:
  // `own`: the table's own pieces per level, the base's first (kept by the caller for
  // the Reach's lifetime).
  explicit Reach(const std::vector<std::vector<Piece>>& own) : own_(own), level_(uint32_t(own.size() - 1)) {
    for (const Piece& p : own.back()) count_ += p.length;
    if (count_) stretches_.push_back({0, 0, uint32_t(count_)});
  }

  // From delta d's version (the level reached) to the one below it, of `below` records;
  // `runs` are d's runs of the table.
  void step_down(const std::vector<Run>& runs, uint64_t below) {
    if (copies_once(runs)) step_stretches(own_[level_]);
    else step_stretches(first_copies(own_[level_]));
    --level_;
    count_ = below;
    whole_ = false;
  }

  // The map for faces of the level reached whose corners are `corners`: nullptr at the
  // result (the identity). Valid until the next call.
  const std::vector<uint32_t>* map(const std::vector<uint32_t>& corners) {
    if (level_ + 1 == own_.size()) return nullptr;
    if (whole_) return &map_;
    if (level_ == 0 || corners.size() >= count_) {
      map_.assign(count_, kNone);
      for (const Stretch& s : stretches_)
        for (uint32_t i = 0; i < s.length; ++i) map_[s.from + i] = s.to + i;
      whole_ = true;
      return &map_;
    }
    if (sparse_.size() < count_) sparse_.resize(count_, kNone);
    for (uint32_t x : touched_) sparse_[x] = kNone;
    touched_.clear();
    for (uint32_t x : corners) {
      if (x >= count_ || sparse_[x] != kNone) continue;
      auto it = std::upper_bound(stretches_.begin(), stretches_.end(), x,
                                 [](uint32_t v, const Stretch& s) { return v < s.from; });
      if (it == stretches_.begin()) continue;
      const Stretch& s = *std::prev(it);
      if (x - s.from >= s.length) continue;
      sparse_[x] = s.to + (x - s.from);
      touched_.push_back(x);
    }
    return &sparse_;
  }

 private:
  struct Stretch {
    uint32_t from, to, length;
  };

  // stretches_ through `own` (pieces of the level reached, copying each record of the
  // level below at most once) to the level below.
  void step_stretches(const std::vector<Piece>& own) {
    std::vector<Stretch> next;
    next.reserve(stretches_.size() + own.size());
    size_t k = 0;
    uint64_t begin = 0;  // where own[k] starts in the level reached
    for (const Stretch& s : stretches_) {
      uint64_t pos = s.from;
      const uint64_t stop = uint64_t(s.from) + s.length;
      while (begin + own[k].length <= pos) begin += own[k++].length;
      while (pos < stop) {
        const Piece& p = own[k];
        const uint64_t end = begin + p.length, take = std::min(stop, end) - pos;
        if (p.level == kBelow) {
          const Stretch t{uint32_t(p.start + (pos - begin)), uint32_t(s.to + (pos - s.from)), uint32_t(take)};
          if (!next.empty() && next.back().from + next.back().length == t.from &&
              next.back().to + next.back().length == t.to)
            next.back().length += t.length;
          else
            next.push_back(t);
        }
        pos += take;
        if (pos == end) begin += own[k++].length;
      }
    }
    auto by_from = [](const Stretch& a, const Stretch& b) { return a.from < b.from; };
    if (!std::is_sorted(next.begin(), next.end(), by_from)) std::sort(next.begin(), next.end(), by_from);
    stretches_.swap(next);
  }

  const std::vector<std::vector<Piece>>& own_;
  bool whole_ = false;
  uint32_t level_;  // the level reached
  uint64_t count_ = 0;
  std::vector<Stretch> stretches_;
  std::vector<uint32_t> map_, sparse_, touched_;
};

// One level's indices (vertices, texcoords, normals, names) -> the result's, walked from
// the result down the chain. Names are matched by their text, as each version has its
// own table.
class IndexMaps {
 public:
  explicit IndexMaps(const Composed& c) : vertices_(c.own_vertices), texcoords_(c.own_texcoords), normals_(c.own_normals) {}

  // The maps for the faces of `src`, a mesh of the level reached.
  FaceMaps face_maps(const Mesh& src, uint8_t source_fields, bool keep_dropped) {
    return FaceMaps{vertices_.map(src.corner_vertices), texcoords_.map(src.corner_texcoords),
                    normals_.map(src.corner_normals), names_identity_ ? nullptr : &names_, source_fields,
                    keep_dropped};
  }

  // From the version of delta d to the one below it (`below` its table sizes and names).
  void step_down(const MeshDelta& d, const TableCounts& below, const std::vector<std::string>& below_names) {
    vertices_.step_down(d.vertex_runs, below.vertices);
    texcoords_.step_down(d.texcoord_runs, below.texcoords);
    normals_.step_down(d.normal_runs, below.normals);
    std::unordered_map<std::string_view, uint32_t> names;
    for (uint32_t i = 0; i < d.added.names.size(); ++i) names.emplace(d.added.names[i], i);
    std::vector<uint32_t> next(below_names.size(), kNone);
    for (uint32_t i = 0; i < below_names.size(); ++i)
      if (auto it = names.find(below_names[i]); it != names.end())
        next[i] = names_identity_ ? it->second : names_[it->second];
    names_.swap(next);
    names_identity_ = false;
  }

 private:
  Reach vertices_, texcoords_, normals_;
  bool names_identity_ = true;
  std::vector<uint32_t> names_;
};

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
  IndexMaps maps(c);
  uint8_t alive = 0xFF;  // the fields every version from this level up to the result's carries
  for (uint32_t s = n; s >= 1 && s >= lowest; --s) {
    if (s < n) alive &= c.fields[s];
    const Mesh& a = deltas[s - 1]->added;
    if (used[s] && s < n) {
      translated[s] = header_of(a);
      append_faces(translated[s], a, 0, uint32_t(a.face_count()), maps.face_maps(a, alive, true), fields);
    }
    if (s > lowest) maps.step_down(*deltas[s - 1], c.counts[s - 1], source(s - 1).names);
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
    else append_faces(child, base, p.start, p.length, maps.face_maps(base, alive, false), fields);
  }
  if (std::string problem = core::mesh_problem(child); !problem.empty())
    throw CorruptObject("mesh delta: rebuilt mesh is invalid: " + problem);
  return child;
}

}  // namespace mvcs::objects
