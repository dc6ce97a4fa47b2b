// A layout writer's output as pieces in file order, planned before any record is
// formatted: bytes to copy, and runs of records the format writes from the mesh. A
// writer walks its layout once to plan (cheap: no numbers are formatted), then write()
// formats the runs, splitting a large file in two halves of about equal bytes that two
// cores format at once; the result is byte for byte what one pass in order writes.
//
// Contract
// - text() keeps a view: the bytes must outlive the plan (the layout's literals do);
//   owned_text() copies.
// - record() appends record `index` of `kind`; consecutive records of one kind become
//   one run.
// - write() calls `put_run(out, kind, first, end)` to format records [first, end) of a
//   kind, and `estimate(kind, first, end)` for their size and work, on this thread
//   and (for outputs of more than about 1 MB) one more. Both must be safe to call
//   concurrently on disjoint ranges (pure formatting of a const mesh is). An exception
//   from either thread is rethrown after both have stopped.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/OutputBuffer.h"

namespace mvcs::core::layout {

class WritePlan {
 public:
  using PutRun = std::function<void(OutputBuffer& out, uint8_t kind, uint32_t first, uint32_t end)>;
  // An estimate of a run's output: its bytes (to size buffers) and the work of
  // formatting it, in the same unit as a byte of text copied (to split the work evenly).
  struct RunSize {
    size_t bytes = 0, work = 0;
  };
  using RunEstimate = std::function<RunSize(uint8_t kind, uint32_t first, uint32_t end)>;

  void text(std::string_view bytes);
  void owned_text(std::string_view bytes);
  void record(uint8_t kind, uint32_t index);

  // The planned file. `trust_styles` as OutputBuffer::trust_styles() for every buffer.
  std::string write(const PutRun& put_run, const RunEstimate& estimate, bool trust_styles) const;

 private:
  static constexpr uint8_t kText = 0xFF;
  struct Piece {
    uint8_t kind = kText;  // kText, or the format's element kind
    uint32_t first = 0, end = 0;
    std::string_view text;
  };
  std::vector<Piece> pieces_;
  std::deque<std::string> owned_;  // owned_text()'s bytes; a deque keeps them in place

  void write_range(OutputBuffer& out, const PutRun& put_run, size_t from, uint32_t from_record, size_t to,
                   uint32_t to_record) const;
};

}  // namespace mvcs::core::layout
