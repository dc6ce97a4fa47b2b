// How long operations report progress. The library only calls these; commands decide
// whether and how to show them (a bar on a terminal's stderr, nothing otherwise).
#pragma once

#include <cstdint>
#include <string_view>

namespace mvcs::vcs {

class Progress {
 public:
  virtual ~Progress() = default;
  virtual void start(std::string_view what, uint64_t total) = 0;  // total 0: unknown
  virtual void advance(uint64_t done) = 0;
  virtual void finish() = 0;
  // Bytes moved so far, for operations that move bytes (transfers); shown beside the count.
  virtual void bytes(uint64_t moved) {}
};

// Calls through a nullable Progress*, so operations need no checks of their own.
class ProgressScope {
 public:
  ProgressScope(Progress* p, std::string_view what, uint64_t total) : p_(p) {
    if (p_) p_->start(what, total);
  }
  ~ProgressScope() {
    if (p_) p_->finish();
  }
  void advance(uint64_t done) {
    if (p_) p_->advance(done);
  }
  void bytes(uint64_t moved) {
    if (p_) p_->bytes(moved);
  }

 private:
  Progress* p_;
};

}  // namespace mvcs::vcs
