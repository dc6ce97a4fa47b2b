// A table of byte records (one per vertex, face, ...) in one buffer, for exact matching.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mvcs::objects {

struct RecordTable {
  std::string bytes;
  std::vector<uint64_t> offsets{0};  // record i is bytes[offsets[i], offsets[i+1])

  size_t size() const { return offsets.size() - 1; }
  std::string_view operator[](size_t i) const {
    return std::string_view(bytes).substr(offsets[i], offsets[i + 1] - offsets[i]);
  }
  void end_record() { offsets.push_back(bytes.size()); }
};

// For each child record, the index of an equal parent record or UINT32_MAX. Each parent
// record is used at most once. Where possible the match continues the previous child's
// run (child c+1 -> parent p+1), so unchanged stretches come out as few long runs.
std::vector<uint32_t> match_records(const RecordTable& parent, const RecordTable& child);

}  // namespace mvcs::objects
