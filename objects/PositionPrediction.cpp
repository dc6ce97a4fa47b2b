#include "objects/PositionPrediction.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "objects/ByteWriter.h"
#include "objects/Decimal.h"
#include "objects/EntropyBytes.h"

namespace mvcs::objects {
namespace {

using core::kNone;

constexpr int64_t kLimit = 100000000000000000;  // 10^17: integers of at most 17 digits
enum Predictor : uint8_t { kFromPrevious = 0, kFromFaces = 1 };
enum Kind : uint8_t { kPrevious = 0, kParallelogram = 1, kAverage = 2 };

// How a vertex is predicted from its faces: a + b − c; the mean of neighbours
// [a, a + b); or the vertex before it (0 for the first).
struct Rule {
  Kind kind = kPrevious;
  uint32_t a = 0, b = 0, c = 0;
};

struct Rules {
  std::vector<Rule> rule;
  std::vector<uint32_t> neighbours;
};

// Each vertex's corners in corner order (faces in block order, then place in the face),
// as what the rules read of them: the next and previous corners' vertices, and in a face
// of 4 the opposite corner's (kNone otherwise). Faces of fewer than 3 corners are left
// out. Contiguous per vertex, one small record per corner, for speed.
struct Occurrence {
  uint32_t next, prev, opposite;
};
struct Occurrences {
  std::vector<uint32_t> start;  // n + 1 offsets into at
  std::vector<Occurrence> at;
};

Occurrences occurrences(const core::Mesh& m, size_t n) {
  const auto& cv = m.corner_vertices;
  const auto& off = m.face_offsets;
  Occurrences o;
  o.start.assign(n + 1, 0);
  const size_t faces = m.face_count();
  for (size_t f = 0; f < faces; ++f)
    if (off[f + 1] - off[f] >= 3)
      for (uint32_t c = off[f]; c < off[f + 1]; ++c) ++o.start[cv[c] + 1];
  for (size_t v = 0; v < n; ++v) o.start[v + 1] += o.start[v];
  o.at.resize(o.start[n]);
  std::vector<uint32_t> slot(o.start.begin(), o.start.end() - 1);
  for (uint32_t f = 0; f < faces; ++f) {
    const uint32_t f0 = off[f], k = off[f + 1] - f0;
    if (k < 3) continue;
    for (uint32_t i = 0; i < k; ++i)
      o.at[slot[cv[f0 + i]]++] = {cv[f0 + (i + 1) % k], cv[f0 + (i + k - 1) % k],
                                  k == 4 ? cv[f0 + (i + 2) % 4] : kNone};
  }
  return o;
}

bool usable(uint32_t x, uint32_t a, uint32_t b, uint32_t v) { return x < v && x != a && x != b; }

// Across edge (a, b): at the first corner of a (in a's corner order) that has b as a
// neighbour and whose other neighbour x is usable for v, x; kNone when there is none.
// (In v's own triangle that other neighbour is v itself, which is never usable.)
uint32_t across(const Occurrences& o, uint32_t a, uint32_t b, uint32_t v) {
  for (uint32_t j = o.start[a]; j < o.start[a + 1]; ++j) {
    const Occurrence& g = o.at[j];
    const uint32_t x = g.next == b ? g.prev : g.prev == b ? g.next : kNone;
    if (x != kNone && usable(x, a, b, v)) return x;
  }
  return kNone;
}

// The parallelogram for v: at its first corner (in corner order) whose neighbours a, b
// come before it and differ, across edge (a, b) or else, in a face of 4, opposite v.
bool parallelogram(const Occurrences& o, uint32_t v, Rule& r) {
  for (uint32_t i = o.start[v]; i < o.start[v + 1]; ++i) {
    const Occurrence& c = o.at[i];
    if (c.next >= v || c.prev >= v || c.next == c.prev) continue;
    uint32_t x = across(o, c.next, c.prev, v);
    if (x == kNone && c.opposite != kNone && usable(c.opposite, c.next, c.prev, v)) x = c.opposite;
    if (x != kNone) {
      r = {kParallelogram, c.next, c.prev, x};
      return true;
    }
  }
  return false;
}

// The rules of docs/format.md, "Predicted positions". They depend on the faces only, so
// the writer and the reader derive the same ones. Corner indices must be below n.
Rules rules(const core::Mesh& m, size_t n) {
  const Occurrences o = occurrences(m, n);
  Rules out;
  out.rule.resize(n);
  std::vector<uint32_t> seen(n, kNone);  // seen[u] == v: u is already among v's neighbours
  for (uint32_t v = 0; v < n; ++v) {
    Rule& r = out.rule[v];
    if (parallelogram(o, v, r)) continue;
    const uint32_t first = uint32_t(out.neighbours.size());
    for (uint32_t i = o.start[v]; i < o.start[v + 1]; ++i)
      for (uint32_t u : {o.at[i].next, o.at[i].prev})
        if (u < v && seen[u] != v) {
          seen[u] = v;
          out.neighbours.push_back(u);
        }
    if (out.neighbours.size() > first) r = {kAverage, first, uint32_t(out.neighbours.size() - first), 0};
  }
  return out;
}

int64_t floor_div(__int128 x, int64_t d) {
  __int128 q = x / d;
  if (x % d != 0 && (x < 0) != (d < 0)) --q;
  return int64_t(q);
}

// Predictor 0, and the rules' last resort: the vertex before (0 for the first).
int64_t previous(const std::vector<int64_t>& q, uint32_t v, int k) { return v ? q[3 * size_t(v - 1) + k] : 0; }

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
  return previous(q, v, k);
}

bool corners_below(const core::Mesh& m, size_t n) {
  for (uint32_t v : m.corner_vertices)
    if (v >= n) return false;
  return true;
}

bool in_range(__int128 x) { return x < kLimit && x > -kLimit; }

// Exact, for any values: each coordinate's shortest decimal, brought to the smallest
// exponent among them.
bool integers_exactly(const std::vector<double>& positions, std::vector<int64_t>& q, int64_t& exponent) {
  std::vector<int64_t> mantissa(positions.size()), exp(positions.size());
  exponent = INT64_MAX;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!split_decimal(positions[i], mantissa[i], exp[i])) return false;
    exponent = std::min(exponent, exp[i]);
  }
  q.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    __int128 x = mantissa[i];
    for (int64_t s = exp[i] - exponent; s > 0 && in_range(x); --s) x *= 10;
    if (!in_range(x)) return false;
    q[i] = int64_t(x);
  }
  return true;
}

// Every coordinate as an integer times 10^exponent, or false when they have no such
// common form within 17 digits. The exponent comes from the shortest decimals of a
// sample; each value is then rounded at it and accepted when it composes back to the
// same bits (a correct form, whether or not the shortest), which is fast. Any value that
// does not falls back to the exact path for all.
bool integers(const std::vector<double>& positions, std::vector<int64_t>& q, int64_t& exponent) {
  const size_t n = positions.size(), step = std::max<size_t>(1, n / 1024);
  exponent = INT64_MAX;
  for (size_t i = 0; i < n; i += step) {
    int64_t m = 0, e = 0;
    if (!split_decimal(positions[i], m, e)) return false;
    exponent = std::min(exponent, e);
  }
  if (exponent < -22 || exponent > 0) return integers_exactly(positions, q, exponent);
  const double scale = std::pow(10.0, double(-exponent));  // exact up to 10^22
  q.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double x = positions[i], y = std::nearbyint(x * scale);
    if (!(std::fabs(y) < 0x1p53) || std::fabs(y) >= double(kLimit)) return integers_exactly(positions, q, exponent);
    q[i] = int64_t(y);
    const std::optional<double> back = compose_decimal(q[i], exponent);
    if (!back || std::bit_cast<uint64_t>(*back) != std::bit_cast<uint64_t>(x))
      return integers_exactly(positions, q, exponent);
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
  ByteWriter w, chosen_sample, decimal_sample;
  w.svarint(exponent);
  constexpr size_t kRuns = 16;
  const size_t run = std::min<size_t>(n, 256);
  std::vector<int64_t> by_faces(n), by_previous(n);
  for (int k = 0; k < 3; ++k) {
    ByteWriter fw, pw;
    for (uint32_t v = 0; v < n; ++v) {
      const int64_t x = q[3 * size_t(v) + k];
      fw.svarint(by_faces[v] = x - predict(r, q, v, k));
      pw.svarint(by_previous[v] = x - previous(q, v, k));
    }
    const bool from_faces = entropy_bytes(fw.bytes()) < entropy_bytes(pw.bytes());
    w.u8(from_faces ? kFromFaces : kFromPrevious);
    w.raw(from_faces ? fw.bytes() : pw.bytes());
    for (size_t i = 0; i < kRuns; ++i) {
      const size_t first = (n - run) * i / (kRuns - 1);
      DecimalStream ds;
      for (size_t v = first; v < first + run; ++v) {
        decimal_sample.decimal_delta(m.positions[3 * v + k], ds);
        chosen_sample.svarint(from_faces ? by_faces[v] : by_previous[v]);
      }
    }
  }
  // The integer domain must pay against the decimal coding (`decimalΔ`): a few long
  // decimals put every value at a fine exponent. Judged on runs of vertices spread over
  // the mesh (a derived mesh may append its new vertices).
  if (entropy_bytes(chosen_sample.bytes()) > entropy_bytes(decimal_sample.bytes())) return std::nullopt;
  return w.take();
}

void decode_predicted_positions(ByteReader& r, core::Mesh& m) {
  const size_t n = m.vertex_count();
  if (m.positions_are_float32) r.fail("predicted positions in a float mesh");
  const int64_t exponent = r.svarint();
  if (exponent < -400 || exponent > 400) r.fail("predicted positions' exponent out of range");
  std::vector<int64_t> q(3 * n);
  std::optional<Rules> faces;
  for (int k = 0; k < 3; ++k) {
    const uint8_t predictor = r.u8();
    if (predictor > kFromFaces) r.fail("bad position predictor");
    if (predictor == kFromFaces && !faces) {
      if (!corners_below(m, n)) r.fail("a corner names a vertex beyond the block");
      faces = rules(m, n);
    }
    for (uint32_t v = 0; v < n; ++v) {
      const int64_t pred = predictor == kFromFaces ? predict(*faces, q, v, k) : previous(q, v, k);
      const __int128 x = __int128(r.svarint()) + pred;
      if (!in_range(x)) r.fail("predicted position out of range");
      q[3 * size_t(v) + k] = int64_t(x);
    }
  }
  for (size_t i = 0; i < q.size(); ++i) m.positions[i] = r.decimal_of(q[i], exponent);
}

}  // namespace mvcs::objects
