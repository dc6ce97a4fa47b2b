// A progress bar on stderr, drawn only when stderr is a terminal and not quieted.
#pragma once

#include <chrono>
#include <string>

#include "vcs/base/Progress.h"

namespace mvcs::commands {

class TerminalProgress : public vcs::Progress {
 public:
  explicit TerminalProgress(bool quiet);
  // The Progress* to hand to library calls: nullptr when nothing should be drawn.
  vcs::Progress* get() { return enabled_ ? this : nullptr; }

  void start(std::string_view what, uint64_t total) override;
  void advance(uint64_t done) override;
  void finish() override;
  void bytes(uint64_t moved) override;

 private:
  void draw(bool final);
  bool enabled_;
  std::string what_;
  uint64_t total_ = 0, done_ = 0;
  uint64_t bytes_ = 0;
  bool has_bytes_ = false;
  std::chrono::steady_clock::time_point started_, last_;
  bool drawn_ = false;
};

}  // namespace mvcs::commands
