#include "core/layout/AdaptLayout.h"

#include <algorithm>
#include <functional>

#include "core/ElementValues.h"
#include "core/PlyWriter.h"
#include "core/layout/ObjLayout.h"
#include "core/layout/OffLayout.h"
#include "core/layout/PlyLayout.h"
#include "core/layout/StlLayout.h"

namespace mvcs::core::layout {
namespace {

uint32_t at(const std::vector<uint32_t>& v, uint32_t k) { return v.empty() ? kNone : v[k]; }

// Whether face f of a and face g of b have the same record: the same corner indices
// (or, for STL, which spells positions, the same corner positions), texcoord and normal
// indices and face values.
bool same_face(const Mesh& a, uint32_t f, const Mesh& b, uint32_t g, bool by_position) {
  const uint32_t n = a.face_size(f);
  if (n != b.face_size(g) || !same_column_values(a.face_columns, f, b.face_columns, g)) return false;
  const uint32_t ao = a.face_offsets[f], bo = b.face_offsets[g];
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t va = a.corner_vertices[ao + k], vb = b.corner_vertices[bo + k];
    if (by_position ? !same_bits(&a.positions[3 * size_t(va)], &b.positions[3 * size_t(vb)], 3) : va != vb) return false;
    if (at(a.corner_texcoords, ao + k) != at(b.corner_texcoords, bo + k) ||
        at(a.corner_normals, ao + k) != at(b.corner_normals, bo + k))
      return false;
  }
  return true;
}

// One element kind of the format: where each `from` record is in `to`, and whether it
// is the same record there.
struct KindMap {
  std::vector<uint32_t> to;
  std::function<bool(uint32_t, uint32_t)> same;
};

KindMap identity(size_t from_count, size_t to_count, std::function<bool(uint32_t, uint32_t)> same) {
  KindMap k{std::vector<uint32_t>(from_count, kNone), std::move(same)};
  for (uint32_t i = 0; i < from_count && i < to_count; ++i) k.to[i] = i;
  return k;
}

class Carrier {
 public:
  Carrier(const FileLayout& from, const std::vector<KindMap>& kinds) : from_(from), kinds_(kinds) {}

  std::optional<FileLayout> run() {
    out_.styles = from_.styles;
    out_.eol = from_.eol;
    out_.texts = from_.texts;
    out_.strips = from_.strips;
    next_.assign(kinds_.size(), 0);
    written_.assign(kinds_.size(), 0);
    cursor_.assign(kinds_.size(), 0);
    for (size_t k = 0, c = 0; k < kinds_.size(); ++k) {
      while (c < from_.exceptions.size() && from_.exceptions[c].element < k) ++c;
      cursor_[k] = c;
    }
    for (const Item& it : from_.items) {
      if (it.kind == Item::Kind::Literal) {
        out_.items.push_back({Item::Kind::Literal, 0, uint32_t(out_.literals.size())});
        out_.literals.push_back(from_.literals[it.value]);
        continue;
      }
      if (it.element >= kinds_.size()) return std::nullopt;
      const uint32_t n = uint32_t(kinds_[it.element].to.size());
      const uint32_t end = it.value == kRest ? n : uint32_t(std::min<uint64_t>(n, uint64_t(next_[it.element]) + it.value));
      if (!carry(it.element, end)) return std::nullopt;
    }
    for (uint8_t k = 0; k < kinds_.size(); ++k)  // records no run reached: written at the end, as walk() does
      if (!carry(k, uint32_t(kinds_[k].to.size()))) return std::nullopt;
    end_runs(out_, kinds_.size());  // the last run of a kind also takes the records `to` adds
    return std::move(out_);
  }

 private:
  // The `from` records of kind k up to `end`, as a run of the ones `to` keeps.
  bool carry(uint8_t k, uint32_t end) {
    const KindMap& kind = kinds_[k];
    const auto& ex = from_.exceptions;
    uint32_t kept = 0;
    for (uint32_t& i = next_[k]; i < end; ++i) {
      const uint32_t j = kind.to[i];
      if (j == kNone) continue;
      if (j != written_[k]) return false;  // kept records must keep their order
      ++written_[k];
      ++kept;
      size_t& c = cursor_[k];
      while (c < ex.size() && ex[c].element == k && ex[c].index < i) ++c;
      if (c < ex.size() && ex[c].element == k && ex[c].index == i && kind.same(i, j)) {
        out_.exceptions.push_back({k, j, uint32_t(out_.literals.size())});
        out_.literals.push_back(from_.literals[ex[c].literal]);
      }
    }
    if (!kept) return true;
    auto& items = out_.items;
    if (!items.empty() && items.back().kind == Item::Kind::Elements && items.back().element == k)
      items.back().value += kept;
    else
      items.push_back({Item::Kind::Elements, k, kept});
    return true;
  }

  const FileLayout& from_;
  const std::vector<KindMap>& kinds_;
  FileLayout out_;
  std::vector<uint32_t> next_, written_;
  std::vector<size_t> cursor_;
};

std::vector<KindMap> obj_kinds(const Mesh& from, const Mesh& to, const RecordMap& map) {
  const size_t dim = from.texcoord_dim;
  const bool same_dim = from.texcoord_dim == to.texcoord_dim;
  std::vector<KindMap> k(5);
  k[kObjVertex] = {map.vertices, [&](uint32_t i, uint32_t j) { return same_vertex_values(from, i, to, j); }};
  k[kObjTexcoord] = identity(from.texcoord_count(), to.texcoord_count(), [&, dim, same_dim](uint32_t i, uint32_t j) {
    return same_dim && same_bits(&from.texcoords[i * dim], &to.texcoords[j * dim], dim);
  });
  k[kObjNormal] = identity(from.normal_count(), to.normal_count(), [&](uint32_t i, uint32_t j) {
    return same_bits(&from.normals[3 * size_t(i)], &to.normals[3 * size_t(j)], 3);
  });
  k[kObjFace] = {map.faces, [&](uint32_t i, uint32_t j) { return same_face(from, i, to, j, false); }};
  k[kObjPolyline] = identity(from.polylines.size(), to.polylines.size(),
                             [&](uint32_t i, uint32_t j) { return from.polylines[i] == to.polylines[j]; });
  return k;
}

// OFF and PLY: vertex and face records; their headers count them.
std::optional<std::vector<KindMap>> counted_kinds(const FileLayout& layout, const Mesh& from, const Mesh& to,
                                                  const RecordMap& map) {
  if (from.vertex_count() != to.vertex_count() || from.face_count() != to.face_count()) return std::nullopt;
  std::vector<KindMap> k(2);
  k[0] = {map.vertices, [&](uint32_t i, uint32_t j) { return same_vertex_values(from, i, to, j); }};
  k[1] = {map.faces, [&](uint32_t i, uint32_t j) { return same_face(from, i, to, j, false); }};
  if (layout.strips.empty()) return k;
  // Tristrips rows stand for runs of faces: they carry over only when every face does.
  for (uint32_t f = 0; f < from.face_count(); ++f)
    if (map.faces[f] != f || !same_face(from, f, to, f, false)) return std::nullopt;
  const size_t rows = ply::Strips::unflatten(layout.strips).row_lengths.size();
  k[1] = identity(rows, rows, [](uint32_t, uint32_t) { return true; });
  return k;
}

}  // namespace

std::optional<FileLayout> adapt_layout(const FileLayout& layout, const Mesh& from, const Mesh& to,
                                       const RecordMap& map) {
  if (layout.verbatim) return std::nullopt;
  if (layout.empty()) return layout;
  std::vector<KindMap> kinds;
  switch (from.format) {
    case MeshFormat::Obj: kinds = obj_kinds(from, to, map); break;
    case MeshFormat::Off:
    case MeshFormat::Ply: {
      auto k = counted_kinds(layout, from, to, map);
      if (!k) return std::nullopt;
      kinds = std::move(*k);
      break;
    }
    case MeshFormat::Stl:
      kinds.push_back({map.faces, [&](uint32_t i, uint32_t j) { return same_face(from, i, to, j, true); }});
      break;
  }
  return Carrier(layout, kinds).run();
}

}  // namespace mvcs::core::layout
