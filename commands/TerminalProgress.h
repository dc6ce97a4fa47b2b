// Progress on stderr in git's form ("Receiving objects:  45% (412/921), 1.20 MiB |
// 3.10 MiB/s", then ", done."), drawn as git draws it: when stderr is a terminal and the
// command is not quieted, or always with --progress (every operation, however short),
// never with --no-progress. On a terminal, nothing is drawn for an operation that ends
// within 300 ms.
#pragma once

#include <chrono>
#include <string>

#include <CLI/CLI.hpp>

#include "vcs/base/Progress.h"

namespace mvcs::commands {

// --progress / --no-progress, as a command's options.
struct ProgressChoice {
  bool force_on = false, force_off = false;
};
void add_progress_options(CLI::App& app, ProgressChoice& choice);

class TerminalProgress : public vcs::Progress {
 public:
  explicit TerminalProgress(bool quiet, const ProgressChoice& choice = {});
  // The Progress* to hand to library calls: nullptr when nothing should be drawn.
  vcs::Progress* get() { return enabled_ ? this : nullptr; }

  void start(std::string_view what, uint64_t total) override;
  void advance(uint64_t done) override;
  void finish() override;
  void bytes(uint64_t moved) override;

 private:
  void draw(bool final);
  bool enabled_, forced_;
  std::string what_;
  uint64_t total_ = 0, done_ = 0;
  uint64_t bytes_ = 0;
  bool has_bytes_ = false;
  std::chrono::steady_clock::time_point started_, last_;
  bool drawn_ = false;
};

}  // namespace mvcs::commands
