#include "objects/PositionPrediction.h"

#include <cstdint>
#include <vector>

#include "objects/ByteWriter.h"
#include "objects/EntropyBytes.h"
#include "objects/MeshRecordCodec.h"

namespace mvcs::objects {
namespace {

using core::kNone;

constexpr int64_t kLimit = 100000000000000000;  // 10^17: integers of at most 17 digits
enum Kind : uint8_t { kPrevious = 0, kParallelogram = 1, kAverage = 2 };

// How a vertex is predicted: a + b − c; the mean of neighbours [a, a + b); or the vertex
// before it (0 for the first).
struct Rule {
  Kind kind = kPrevious;
  uint32_t a = 0, b = 0, c = 0;
};

struct Rules {
  std::vector<Rule> rule;
  std::vector<uint32_t> neighbours;
};

// Each vertex's corners, in corner order (so by face, then by place in the face).
struct Occurrences {
  std::vector<uint32_t> start, corner, face;  // start: n + 1 offsets into corner; face: per corner
};

Occurrences occurrences(const core::Mesh& m, size_t n) {
  const auto& cv = m.corner_vertices;
  Occurrences o;
  o.face.resize(cv.size());
  for (uint32_t f = 0; f < m.face_count(); ++f)
    for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) o.face[c] = f;
  o.start.assign(n + 1, 0);
  for (uint32_t v : cv) ++o.start[v + 1];
  for (size_t v = 0; v < n; ++v) o.start[v + 1] += o.start[v];
  o.corner.resize(cv.size());
  std::vector<uint32_t> next(o.start.begin(), o.start.end() - 1);
  for (uint32_t c = 0; c < cv.size(); ++c) o.corner[next[cv[c]]++] = c;
  return o;
}

// The vertex across edge (a, b) from face f, for predicting v: in the first other face
// (in a's corner order) that also has b, its first corner before v that is none of a, b
// and v. kNone when there is none.
uint32_t across(const core::Mesh& m, const Occurrences& o, uint32_t a, uint32_t b, uint32_t f, uint32_t v) {
  const auto& cv = m.corner_vertices;
  for (uint32_t i = o.start[a]; i < o.start[a + 1]; ++i) {
    const uint32_t g = o.face[o.corner[i]];
    if (g == f) continue;
    const uint32_t g0 = m.face_offsets[g], g1 = m.face_offsets[g + 1];
    bool has_b = false;
    for (uint32_t c = g0; c < g1 && !has_b; ++c) has_b = cv[c] == b;
    if (!has_b) continue;
    for (uint32_t c = g0; c < g1; ++c)
      if (cv[c] < v && cv[c] != a && cv[c] != b && cv[c] != v) return cv[c];
  }
  return kNone;
}

// The rules of docs/format.md, "Predicted positions". They depend on the faces only, so
// the writer and the reader derive the same ones. Corner indices must be below n.
Rules rules(const core::Mesh& m, size_t n) {
  const Occurrences o = occurrences(m, n);
  const auto& cv = m.corner_vertices;
  Rules out;
  out.rule.resize(n);
  std::vector<uint32_t> seen(n, kNone);  // seen[u] == v: u is already among v's neighbours
  for (uint32_t v = 0; v < n; ++v) {
    Rule r;
    const uint32_t first = uint32_t(out.neighbours.size());
    for (uint32_t i = o.start[v]; i < o.start[v + 1] && r.kind != kParallelogram; ++i) {
      const uint32_t c = o.corner[i], f = o.face[c], f0 = m.face_offsets[f], k = m.face_offsets[f + 1] - f0;
      if (k < 3) continue;
      const uint32_t at = c - f0, a = cv[f0 + (at + 1) % k], b = cv[f0 + (at + k - 1) % k];
      for (uint32_t u : {a, b})
        if (u < v && seen[u] != v) {
          seen[u] = v;
          out.neighbours.push_back(u);
        }
      if (a >= v || b >= v || a == b) continue;
      uint32_t x = across(m, o, a, b, f, v);
      if (x == kNone && k == 4) {
        const uint32_t y = cv[f0 + (at + 2) % 4];
        if (y < v && y != a && y != b && y != v) x = y;
      }
      if (x != kNone) r = {kParallelogram, a, b, x};
    }
    if (r.kind == kParallelogram) out.neighbours.resize(first);
    else if (out.neighbours.size() > first) r = {kAverage, first, uint32_t(out.neighbours.size() - first), 0};
    out.rule[v] = r;
  }
  return out;
}

int64_t floor_div(__int128 x, int64_t d) {
  __int128 q = x / d;
  if ((x % d != 0) && ((x < 0) != (d < 0))) --q;
  return int64_t(q);
}

// The prediction of axis `k` of vertex v from the integers of the vertices before it.
int64_t predict(const Rules& rules, const std::vector<int64_t>& q, uint32_t v, int k) {
  const Rule& r = rules.rule[v];
  switch (r.kind) {
    case kParallelogram: return q[3 * size_t(r.a) + k] + q[3 * size_t(r.b) + k] - q[3 * size_t(r.c) + k];
    case kAverage: {
      __int128 sum = 0;
      for (uint32_t i = r.a; i < r.a + r.b; ++i) sum += q[3 * size_t(rules.neighbours[i]) + k];
      return floor_div(sum, r.b);
    }
    case kPrevious: break;
  }
  return v ? q[3 * size_t(v - 1) + k] : 0;
}

bool corners_below(const core::Mesh& m, size_t n) {
  for (uint32_t v : m.corner_vertices)
    if (v >= n) return false;
  return true;
}

// Every coordinate as an integer times 10^exponent, or false when they have no such
// common form within 17 digits.
bool integers(const std::vector<double>& positions, std::vector<int64_t>& q, int64_t& exponent) {
  std::vector<int64_t> mantissa(positions.size()), exp(positions.size());
  exponent = INT64_MAX;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!split_decimal(positions[i], mantissa[i], exp[i])) return false;
    exponent = std::min(exponent, exp[i]);
  }
  q.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    __int128 x = mantissa[i];
    for (int64_t s = exp[i] - exponent; s > 0; --s) {
      x *= 10;
      if (x >= kLimit || x <= -kLimit) return false;
    }
    if (x >= kLimit || x <= -kLimit) return false;
    q[i] = int64_t(x);
  }
  return true;
}

}  // namespace

std::optional<std::string> encode_predicted_positions(const core::Mesh& m) {
  const size_t n = m.vertex_count();
  if (n == 0 || m.positions_are_float32 || !corners_below(m, n)) return std::nullopt;
  std::vector<int64_t> q;
  int64_t exponent = 0;
  if (!integers(m.positions, q, exponent)) return std::nullopt;
  const Rules r = rules(m, n);
  ByteWriter w;
  w.svarint(exponent);
  for (int k = 0; k < 3; ++k)
    for (uint32_t v = 0; v < n; ++v) w.svarint(q[3 * size_t(v) + k] - predict(r, q, v, k));
  ByteWriter delta;
  MeshRecordCodec::write_positions(delta, m, {});
  if (entropy_bytes(w.bytes()) >= entropy_bytes(delta.bytes())) return std::nullopt;
  return w.take();
}

void decode_predicted_positions(ByteReader& r, core::Mesh& m) {
  const size_t n = m.vertex_count();
  if (m.positions_are_float32) r.fail("predicted positions in a float mesh");
  if (!corners_below(m, n)) r.fail("a corner names a vertex beyond the block");
  const int64_t exponent = r.svarint();
  if (exponent < -400 || exponent > 400) r.fail("predicted positions' exponent out of range");
  const Rules rules_of_faces = rules(m, n);
  std::vector<int64_t> q(3 * n);
  for (int k = 0; k < 3; ++k)
    for (uint32_t v = 0; v < n; ++v) {
      const __int128 x = __int128(r.svarint()) + predict(rules_of_faces, q, v, k);
      if (x >= kLimit || x <= -kLimit) r.fail("predicted position out of range");
      q[3 * size_t(v) + k] = int64_t(x);
    }
  for (size_t i = 0; i < q.size(); ++i) m.positions[i] = r.compose_decimal(q[i], exponent);
}

}  // namespace mvcs::objects
