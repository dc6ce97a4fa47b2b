#include "commands/TerminalProgress.h"

#include <unistd.h>

#include <cstdio>

namespace mvcs::commands {
namespace {
// Short operations finish before this and never draw: no flicker on small repositories.
constexpr auto kDelay = std::chrono::milliseconds(300);
constexpr auto kInterval = std::chrono::milliseconds(100);
}  // namespace

void add_progress_options(CLI::App& app, ProgressChoice& choice) {
  auto on = app.add_flag("--progress", choice.force_on, "Show progress on stderr even when it is not a terminal (or with -q)");
  app.add_flag("--no-progress", choice.force_off, "Never show progress")->excludes(on);
}

TerminalProgress::TerminalProgress(bool quiet, const ProgressChoice& choice)
    : enabled_(choice.force_on || (!choice.force_off && !quiet && ::isatty(STDERR_FILENO))), forced_(choice.force_on) {}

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
  // Forced progress is for logs and scripts: every operation shows, however short.
  if ((!forced_ && now - started_ < kDelay) || (drawn_ && now - last_ < kInterval)) return;
  last_ = now;
  draw(false);
}

void TerminalProgress::bytes(uint64_t moved) {
  bytes_ = moved;
  has_bytes_ = true;
}

void TerminalProgress::finish() {
  if (drawn_ || forced_) draw(true);
}

void TerminalProgress::draw(bool final) {
  drawn_ = true;
  // git's units: KiB below a MiB, then MiB, then GiB, two decimals.
  auto human = [](double b, char* out, size_t n, const char* suffix) {
    const char* unit = "KiB";
    double v = b / 1024;
    if (b >= double(1 << 30)) unit = "GiB", v = b / double(1 << 30);
    else if (b >= double(1 << 20)) unit = "MiB", v = b / double(1 << 20);
    std::snprintf(out, n, "%.2f %s%s", v, unit, suffix);
  };
  char moved[96] = "";
  if (has_bytes_) {
    char amount[32], rate[32];
    human(double(bytes_), amount, sizeof amount, "");
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    human(seconds > 0 ? double(bytes_) / seconds : 0, rate, sizeof rate, "/s");
    std::snprintf(moved, sizeof moved, ", %s | %s", amount, rate);
  }
  if (total_ == 0) {
    std::fprintf(stderr, "\r%s: %llu%s%s", what_.c_str(), (unsigned long long)done_, moved, final ? ", done.\n" : "");
    return;
  }
  uint64_t shown = final ? total_ : done_;
  std::fprintf(stderr, "\r%s: %3d%% (%llu/%llu)%s%s", what_.c_str(), int(100 * shown / total_), (unsigned long long)shown,
               (unsigned long long)total_, moved, final ? ", done.\n" : "");
}

}  // namespace mvcs::commands
