#include "commands/TerminalProgress.h"

#include <unistd.h>

#include <cstdio>

namespace mvcs::commands {
namespace {
// Short operations finish before this and never draw: no flicker on small repositories.
constexpr auto kDelay = std::chrono::milliseconds(300);
constexpr auto kInterval = std::chrono::milliseconds(100);
}  // namespace

TerminalProgress::TerminalProgress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO)) {}

void TerminalProgress::start(std::string_view what, uint64_t total) {
  what_ = what;
  total_ = total;
  done_ = 0;
  bytes_ = 0;
  has_bytes_ = false;
  drawn_ = false;
  started_ = last_ = std::chrono::steady_clock::now();
}

void TerminalProgress::advance(uint64_t done) {
  done_ = done;
  auto now = std::chrono::steady_clock::now();
  if (now - started_ < kDelay || now - last_ < kInterval) return;
  last_ = now;
  draw(false);
}

void TerminalProgress::bytes(uint64_t moved) {
  bytes_ = moved;
  has_bytes_ = true;
}

void TerminalProgress::finish() {
  if (drawn_) draw(true);
}

void TerminalProgress::draw(bool final) {
  drawn_ = true;
  char moved[48] = "";
  if (has_bytes_) {
    double b = double(bytes_);
    const char* unit = b >= 1 << 20 ? "MiB" : "KiB";
    std::snprintf(moved, sizeof moved, " | %.2f %s", b / (b >= 1 << 20 ? 1 << 20 : 1 << 10), unit);
  }
  if (total_ == 0) {
    std::fprintf(stderr, "\r%s: %llu%s%s", what_.c_str(), (unsigned long long)done_, moved, final ? ", done.\n" : "");
    return;
  }
  constexpr int kWidth = 30;
  uint64_t shown = final ? total_ : done_;
  int filled = int(kWidth * shown / total_);
  std::string bar(size_t(filled), '#');
  bar.resize(kWidth, ' ');
  std::fprintf(stderr, "\r%s: [%s] %3d%% (%llu/%llu)%s%s", what_.c_str(), bar.c_str(), int(100 * shown / total_),
               (unsigned long long)shown, (unsigned long long)total_, moved, final ? ", done.\n" : "");
}

}  // namespace mvcs::commands
