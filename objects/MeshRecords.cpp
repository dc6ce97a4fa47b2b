#include "objects/MeshRecords.h"

#include <cstring>
#include <string>
#include <vector>

#include "core/ElementValues.h"
#include "objects/ContentHash.h"

namespace mvcs::objects {
using core::kNone;
using core::Mesh;

namespace {

void put_u32(std::string& out, uint32_t v) {
  char b[4] = {char(v), char(v >> 8), char(v >> 16), char(v >> 24)};
  out.append(b, 4);
}

void put_f64(std::string& out, double d) {
  uint64_t v;
  std::memcpy(&v, &d, 8);
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = char(v >> (8 * i));
  out.append(b, 8);
}

void put_column_value(std::string& out, const core::Column& c, size_t i) {
  if (!c.is_list) { put_f64(out, c.values[i]); return; }
  put_u32(out, c.offsets[i + 1] - c.offsets[i]);
  for (uint32_t k = c.offsets[i]; k < c.offsets[i + 1]; ++k) put_f64(out, c.values[k]);
}

void put_name(std::string& out, const Mesh& m, const std::vector<uint32_t>& state, size_t f) {
  uint32_t n = state.empty() ? kNone : state[f];
  if (n == kNone) { out.push_back(0); return; }
  out.push_back(1);
  put_u32(out, uint32_t(m.names[n].size()));
  out.append(m.names[n]);
}

void put_corner(std::string& out, const Mesh& m, uint32_t c) {
  uint32_t v = m.corner_vertices[c];
  for (int k = 0; k < 3; ++k) put_f64(out, m.positions[3 * size_t(v) + k]);
  for (const auto& col : m.vertex_columns) put_column_value(out, col, v);
  uint32_t t = m.corner_texcoords.empty() ? kNone : m.corner_texcoords[c];
  out.push_back(t != kNone);
  if (t != kNone)
    for (int k = 0; k < m.texcoord_dim; ++k) put_f64(out, m.texcoords[size_t(t) * m.texcoord_dim + k]);
  uint32_t n = m.corner_normals.empty() ? kNone : m.corner_normals[c];
  out.push_back(n != kNone);
  if (n != kNone)
    for (int k = 0; k < 3; ++k) put_f64(out, m.normals[size_t(n) * 3 + k]);
}

// Booth's least-rotation algorithm over n elements compared through `at(i)`, then the
// smallest start among equal rotations (the result modulo the sequence's period), as the
// direct comparison would pick.
template <class At>
uint32_t booth_least_rotation(size_t n, const At& at) {
  std::vector<long> f(2 * n, -1);
  size_t k = 0;
  for (size_t j = 1; j < 2 * n; ++j) {
    auto sj = at(j);
    long i = f[j - k - 1];
    while (i != -1 && sj != at(k + size_t(i) + 1)) {
      if (sj < at(k + size_t(i) + 1)) k = j - size_t(i) - 1;
      i = f[size_t(i)];
    }
    if (sj != at(k + size_t(i) + 1)) {  // here i == -1
      if (sj < at(k)) k = j;
      f[j - k] = -1;
    } else {
      f[j - k] = i + 1;
    }
  }
  // Period by the prefix function: equal rotations repeat every `period` corners.
  std::vector<size_t> pi(n, 0);
  for (size_t q = 1; q < n; ++q) {
    size_t m = pi[q - 1];
    while (m > 0 && at(q) != at(m)) m = pi[m - 1];
    if (at(q) == at(m)) ++m;
    pi[q] = m;
  }
  size_t period = n - pi[n - 1];
  if (n % period) period = n;
  return uint32_t(k % n % period);
}

// Canonical start of face f given its corner records in `corners` (offsets in `at`).
uint32_t least_rotation(std::string_view corners, const std::vector<size_t>& at) {
  size_t n = at.size() - 1;
  auto corner = [&](size_t i) { return corners.substr(at[i % n], at[i % n + 1] - at[i % n]); };
  // Large faces whose corners repeat (a hand-made n-gon over coincident vertices) would
  // make the direct comparison quadratic; Booth's algorithm is linear.
  if (n > 16) return booth_least_rotation(n, corner);
  uint32_t best = 0;
  for (uint32_t r = 1; r < n; ++r) {
    for (size_t k = 0; k < n; ++k) {
      int cmp = corner(r + k).compare(corner(best + k));
      if (cmp < 0) { best = r; break; }
      if (cmp > 0) break;
    }
  }
  return best;
}

class FaceRecordBuilder {
 public:
  explicit FaceRecordBuilder(const Mesh& m) : m_(m) {}

  uint32_t rotation(size_t f) {
    corners_.clear();
    at_.assign(1, 0);
    for (uint32_t c = m_.face_offsets[f]; c < m_.face_offsets[f + 1]; ++c) {
      put_corner(corners_, m_, c);
      at_.push_back(corners_.size());
    }
    return least_rotation(corners_, at_);
  }

  void append(std::string& out, size_t f) {
    uint32_t r = rotation(f);
    size_t n = at_.size() - 1;
    put_u32(out, uint32_t(n));
    out.append(corners_, at_[r], corners_.size() - at_[r]);
    out.append(corners_, 0, at_[r]);
    for (const auto& col : m_.face_columns) put_column_value(out, col, f);
    put_name(out, m_, m_.face_objects, f);
    put_name(out, m_, m_.face_groups, f);
    put_name(out, m_, m_.face_materials, f);
    put_u32(out, m_.face_smoothing.empty() ? 0 : m_.face_smoothing[f]);
  }

 private:
  const Mesh& m_;
  std::string corners_;
  std::vector<size_t> at_;
};

}  // namespace

std::string face_record(const Mesh& m, size_t f) {
  std::string out;
  FaceRecordBuilder(m).append(out, f);
  return out;
}

std::vector<RecordKey> face_keys(const Mesh& m) {
  std::vector<RecordKey> keys(m.face_count());
  FaceRecordBuilder b(m);
  std::string record;
  for (size_t f = 0; f < keys.size(); ++f) {
    record.clear();
    b.append(record, f);
    keys[f] = record_key(record);
  }
  return keys;
}

RecordKey face_key(const Mesh& m, size_t f) { return record_key(face_record(m, f)); }

uint32_t canonical_rotation(const Mesh& m, size_t f) { return FaceRecordBuilder(m).rotation(f); }

namespace {
void put_vertex(std::string& record, const Mesh& m, size_t v) {
  for (int k = 0; k < 3; ++k) put_f64(record, m.positions[3 * v + k]);
  for (const auto& col : m.vertex_columns) put_column_value(record, col, v);
}
}  // namespace

std::vector<RecordKey> vertex_keys(const Mesh& m) {
  std::vector<RecordKey> keys(m.vertex_count());
  std::string record;
  for (size_t v = 0; v < keys.size(); ++v) {
    record.clear();
    put_vertex(record, m, v);
    keys[v] = record_key(record);
  }
  return keys;
}

RecordKey vertex_key(const Mesh& m, size_t v) {
  std::string record;
  put_vertex(record, m, v);
  return record_key(record);
}

namespace {
RecordKey pool_key(const std::vector<double>& values, size_t dim, size_t i) {
  return record_key(std::string_view(reinterpret_cast<const char*>(values.data() + i * dim), dim * sizeof(double)));
}
std::vector<RecordKey> pool_keys(const std::vector<double>& values, size_t dim) {
  std::vector<RecordKey> keys(dim ? values.size() / dim : 0);
  for (size_t i = 0; i < keys.size(); ++i) keys[i] = pool_key(values, dim, i);
  return keys;
}

// Two optional pool entries (kNone: absent) with the same value bits.
bool same_entry(const std::vector<uint32_t>& ca, const std::vector<double>& pa, size_t ka, const std::vector<uint32_t>& cb,
                const std::vector<double>& pb, size_t kb, size_t dim) {
  const uint32_t ia = ca.empty() ? kNone : ca[ka], ib = cb.empty() ? kNone : cb[kb];
  if (ia == kNone || ib == kNone) return ia == ib;
  return core::same_bits(&pa[ia * dim], &pb[ib * dim], dim);
}

bool same_name(const Mesh& a, const std::vector<uint32_t>& sa, size_t fa, const Mesh& b, const std::vector<uint32_t>& sb,
               size_t fb) {
  const uint32_t na = sa.empty() ? kNone : sa[fa], nb = sb.empty() ? kNone : sb[fb];
  if (na == kNone || nb == kNone) return na == nb;
  return a.names[na] == b.names[nb];
}
}  // namespace

std::vector<RecordKey> texcoord_keys(const Mesh& m) { return pool_keys(m.texcoords, m.texcoord_dim); }
std::vector<RecordKey> normal_keys(const Mesh& m) { return pool_keys(m.normals, 3); }
RecordKey texcoord_key(const Mesh& m, size_t i) { return pool_key(m.texcoords, m.texcoord_dim, i); }
RecordKey normal_key(const Mesh& m, size_t i) { return pool_key(m.normals, 3, i); }

bool same_vertex_record(const Mesh& a, size_t va, const Mesh& b, size_t vb) { return core::same_vertex_values(a, va, b, vb); }

bool same_texcoord_entry(const Mesh& a, size_t ia, const Mesh& b, size_t ib) {
  return a.texcoord_dim == b.texcoord_dim && core::same_bits(&a.texcoords[ia * a.texcoord_dim], &b.texcoords[ib * b.texcoord_dim], a.texcoord_dim);
}

bool same_normal_entry(const Mesh& a, size_t ia, const Mesh& b, size_t ib) {
  return core::same_bits(&a.normals[3 * ia], &b.normals[3 * ib], 3);
}

bool same_face_as_stored(const Mesh& a, size_t fa, const Mesh& b, size_t fb) {
  const uint32_t n = a.face_size(fa);
  if (n != b.face_size(fb) || a.texcoord_dim != b.texcoord_dim) return false;
  const uint32_t oa = a.face_offsets[fa], ob = b.face_offsets[fb];
  for (uint32_t k = 0; k < n; ++k) {
    if (!same_vertex_record(a, a.corner_vertices[oa + k], b, b.corner_vertices[ob + k])) return false;
    if (!same_entry(a.corner_texcoords, a.texcoords, oa + k, b.corner_texcoords, b.texcoords, ob + k, a.texcoord_dim) ||
        !same_entry(a.corner_normals, a.normals, oa + k, b.corner_normals, b.normals, ob + k, 3))
      return false;
  }
  const uint32_t sa = a.face_smoothing.empty() ? 0 : a.face_smoothing[fa];
  const uint32_t sb = b.face_smoothing.empty() ? 0 : b.face_smoothing[fb];
  return sa == sb && core::same_column_values(a.face_columns, fa, b.face_columns, fb) &&
         same_name(a, a.face_objects, fa, b, b.face_objects, fb) && same_name(a, a.face_groups, fa, b, b.face_groups, fb) &&
         same_name(a, a.face_materials, fa, b, b.face_materials, fb);
}

FaceHash face_hash(std::string_view face_record) {
  ObjectId full = sha256(face_record);
  FaceHash h;
  std::memcpy(h.data(), full.bytes.data(), h.size());
  return h;
}

}  // namespace mvcs::objects
