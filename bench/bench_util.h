// Shared helpers for the bench/ programs: medians, running the mvcs CLI as a child
// process (wall time and the child's peak RSS from wait4), default paths, temp dirs.
// Header only: every bench/*.cpp becomes its own executable, this file does not.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

namespace fs = std::filesystem;

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct ProcResult {
  int status = -1;       // exit code, or 128+signal
  double seconds = 0;    // wall clock, fork to reap
  double cpu_seconds = 0;  // the child's user + system CPU time
  long max_rss_kb = 0;   // the child's peak resident set (ru_maxrss)
  std::string output;    // stdout+stderr of the child
};

// Runs argv in `cwd`, capturing its output to a temp file. No shell involved.
inline ProcResult run(const std::vector<std::string>& argv, const fs::path& cwd) {
  char out_path[] = "/tmp/mvcs-bench-out-XXXXXX";
  int out_fd = mkstemp(out_path);
  if (out_fd < 0) throw std::runtime_error("mkstemp failed");
  ProcResult r;
  auto t0 = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    int devnull = open("/dev/null", O_RDONLY);
    dup2(devnull, 0);
    dup2(out_fd, 1);
    dup2(out_fd, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  struct rusage ru {};
  while (wait4(pid, &status, 0, &ru) < 0) {
    if (errno != EINTR) throw std::runtime_error("wait4 failed");
  }
  r.seconds = seconds_since(t0);
  r.max_rss_kb = ru.ru_maxrss;
  r.cpu_seconds = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                  double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(out_path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  close(out_fd);
  unlink(out_path);
  return r;
}

// Like run(), but raises when the command fails.
inline ProcResult run_ok(const std::vector<std::string>& argv, const fs::path& cwd) {
  ProcResult r = run(argv, cwd);
  if (r.status != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    throw std::runtime_error("command failed (" + std::to_string(r.status) + "): " + cmd + "\n" + r.output);
  }
  return r;
}

inline std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_all(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// Directory holding this executable (the build directory).
inline fs::path self_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

// The CLI: argv value if given, else ./mvcs, else the mvcs next to this executable.
inline fs::path default_cli(const char* arg) {
  if (arg && *arg) return fs::absolute(arg);
  if (fs::exists("mvcs")) return fs::absolute("mvcs");
  return self_dir() / "mvcs";
}

// The shared data directory: $MVCS_SHARED_DATA, else ../shared/data next to the source
// tree (found from this file's path), else relative to the working directory.
inline fs::path shared_data() {
  if (const char* e = std::getenv("MVCS_SHARED_DATA"); e && *e) return e;
  fs::path here = fs::path(__FILE__).parent_path();  // .../main/bench
  for (fs::path c : {here / ".." / ".." / "shared" / "data", fs::path("../shared/data"),
                     fs::path("../../shared/data"), fs::path("/work/shared/data")})
    if (fs::is_directory(c)) return fs::weakly_canonical(c);
  return "../shared/data";
}

inline fs::path make_temp_dir(const char* tag) {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base && *base ? base : "/tmp") + "/" + tag + "-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  return fs::path(buf.data());
}

inline void set_identity() {
  setenv("MVCS_AUTHOR_NAME", "Bench", 0);
  setenv("MVCS_AUTHOR_EMAIL", "bench@example.com", 0);
  setenv("MVCS_AUTHOR_DATE", "@1700000000 +0000", 0);
}

// Machine load, printed with the figures: the benchmarks run on a shared 2-core box.
inline std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

inline long self_max_rss_kb() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

inline std::string du_sb(const fs::path& p) {
  std::string cmd = "du -sb '" + p.string() + "' 2>/dev/null";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return "?";
  char buf[256] = {0};
  std::string s = fgets(buf, sizeof buf, f) ? buf : "?";
  pclose(f);
  return s.substr(0, s.find_first_of("\t "));
}

}  // namespace bench
