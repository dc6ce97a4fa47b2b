#include "core/layout/WritePlan.h"

#include <exception>
#include <thread>

namespace mvcs::core::layout {

void WritePlan::text(std::string_view bytes) {
  if (!bytes.empty()) pieces_.push_back({kText, 0, 0, bytes});
}

void WritePlan::owned_text(std::string_view bytes) {
  if (bytes.empty()) return;
  owned_.emplace_back(bytes);
  text(owned_.back());
}

void WritePlan::record(uint8_t kind, uint32_t index) {
  if (!pieces_.empty() && pieces_.back().kind == kind && pieces_.back().end == index) {
    ++pieces_.back().end;
    return;
  }
  pieces_.push_back({kind, index, index + 1, {}});
}

// Pieces [from, to] where the first starts at record `from_record` and the last ends
// before `to_record` (both apply to runs only; kText pieces are whole).
void WritePlan::write_range(OutputBuffer& out, const PutRun& put_run, size_t from, uint32_t from_record, size_t to,
                            uint32_t to_record) const {
  for (size_t i = from; i <= to && i < pieces_.size(); ++i) {
    const Piece& p = pieces_[i];
    if (p.kind == kText) {
      out.put(p.text);
      continue;
    }
    uint32_t first = i == from ? std::max(p.first, from_record) : p.first;
    uint32_t end = i == to ? std::min(p.end, to_record) : p.end;
    if (first < end) put_run(out, p.kind, first, end);
  }
}

std::string WritePlan::write(const PutRun& put_run, const RunEstimate& estimate, bool trust_styles) const {
  std::vector<size_t> work(pieces_.size());
  size_t bytes = 0, total = 0;
  for (size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& p = pieces_[i];
    const RunSize r = p.kind == kText ? RunSize{p.text.size(), p.text.size()} : estimate(p.kind, p.first, p.end);
    bytes += r.bytes;
    total += work[i] = r.work;
  }
  // Below about 1 MB a second thread costs more than it saves.
  constexpr size_t kParallelWork = 1 << 20;
  OutputBuffer out(bytes + bytes / 8 + 1024);
  if (trust_styles) out.trust_styles();
  if (total < kParallelWork || pieces_.empty()) {
    write_range(out, put_run, 0, 0, pieces_.size() - 1, UINT32_MAX);
    return out.take();
  }
  // The split: the piece where half the work is reached, cut (if a run) in proportion.
  size_t cut = 0, before = 0;
  while (cut + 1 < pieces_.size() && before + work[cut] < total / 2) before += work[cut++];
  const Piece& c = pieces_[cut];
  uint32_t cut_record = 0;
  if (c.kind != kText && work[cut] > 0)
    cut_record = c.first + uint32_t(uint64_t(c.end - c.first) * (total / 2 - before) / work[cut]);
  std::string second;
  std::exception_ptr failed;
  {
    // A kText piece at the cut goes wholly to the second half. The second buffer lives
    // on its own thread's stack: beside `out`, the two size counters would share a
    // cache line that both cores write on every append (that made both halves slower
    // than the whole).
    std::jthread other([&] {
      try {
        OutputBuffer half(bytes / 2 + bytes / 8 + 1024);
        if (trust_styles) half.trust_styles();
        write_range(half, put_run, cut, c.kind == kText ? 0 : cut_record, pieces_.size() - 1, UINT32_MAX);
        second = half.take();
      } catch (...) {
        failed = std::current_exception();
      }
    });
    if (c.kind != kText) write_range(out, put_run, 0, 0, cut, cut_record);
    else if (cut > 0) write_range(out, put_run, 0, 0, cut - 1, UINT32_MAX);
  }
  if (failed) std::rethrow_exception(failed);
  out.put(second);
  return out.take();
}

}  // namespace mvcs::core::layout
