// End-to-end harness: runs the real `mvcs` binary (MVCS_BINARY) in a fresh temporary
// directory, with a controlled environment, and captures exit code, stdout and stderr.
//
//   mvcs::test::CliHarness h;            // makes /tmp/mvcs-e2e-XXXXXX/{work,home,io}
//   h.must({"init"});                     // runs `mvcs init` in work/, expects exit 0
//   h.copy_shared("meshes/c3d_suzanne.obj", "a.obj");
//   auto r = h.run({"add", "a.obj"});     // r.exit, r.out, r.err
//   ...                                   // the directory is removed by the destructor
//
// The child gets the parent's environment minus every MVCS_* variable and HOME, then
// HOME=<tmp>/home (so ~/.mvcsconfig is isolated), MVCS_AUTHOR_NAME/EMAIL and
// MVCS_AUTHOR_DATE="@1700000000 +0000" (reproducible ids), then the caller's overrides.
// Captured output goes to files outside the work tree so it never shows as untracked.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>


extern char** environ;

namespace mvcs::test {

namespace fs = std::filesystem;

// `--json` output as the tests read it: nlohmann's parser (strict, UTF-8 checked), with
// object members kept in the order mvcs wrote them.
using Json = nlohmann::ordered_json;

// An object's keys in order.
inline std::vector<std::string> keys_of(const Json& object) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : object.items()) keys.push_back(k);
  return keys;
}

inline constexpr const char* kAuthorName = "Test User";
inline constexpr const char* kAuthorEmail = "test@example.com";
inline constexpr const char* kAuthorDate = "@1700000000 +0000";

// Exit codes of the mvcs contract (commands/CommandRunner.h).
inline constexpr int kExitOk = 0, kExitNo = 1, kExitError = 2;

inline fs::path shared_dir() { return fs::path(MVCS_SHARED_DIR); }
inline fs::path shared_data(const std::string& rel) { return shared_dir() / "data" / rel; }
inline fs::path shared_tool(const std::string& name) { return shared_dir() / "tools" / name; }
inline const char* python3() { return "/usr/bin/python3"; }

struct CliResult {
  int exit = -1;        // exit status, or -1 when killed by a signal
  int signal = 0;       // the signal that ended the child, if any
  bool timed_out = false;
  std::string out, err;
  std::string command;  // for messages

  bool ok() const { return exit == 0; }
  // A one-paragraph description for assertion messages.
  std::string describe() const {
    std::ostringstream s;
    s << "`" << command << "` -> ";
    if (timed_out) s << "TIMED OUT (killed)";
    else if (signal) s << "killed by signal " << signal << " (" << strsignal(signal) << ")";
    else s << "exit " << exit;
    auto clip = [](const std::string& t) { return t.size() > 2000 ? t.substr(0, 2000) + "...[cut]" : t; };
    s << "\n--- stdout ---\n" << clip(out) << "\n--- stderr ---\n" << clip(err);
    return s.str();
  }
};

struct CliOptions {
  std::vector<std::pair<std::string, std::string>> env;  // set (after the defaults)
  std::vector<std::string> unset_env;                    // removed (after the defaults)
  std::string cwd;               // relative to the work tree ("" = the work tree itself)
  uint64_t address_space = 0;    // RLIMIT_AS for the child in bytes (0 = unlimited)
  double timeout_seconds = 120;  // the child is SIGKILLed after this long
  std::string stdin_data;        // fed on standard input (default: /dev/null)
};

// A started child process (see CliHarness::start).
struct Child {
  pid_t pid = -1;
  std::string out_file, err_file, command;
  bool reaped = false;
  int status = 0;
};

inline std::string read_whole_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_whole_file(const fs::path& p, std::string_view bytes) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

inline bool contains(const std::string& hay, std::string_view needle) { return hay.find(needle) != std::string::npos; }

class CliHarness {
 public:
  CliHarness() {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/mvcs-e2e-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed: " + std::string(std::strerror(errno)));
    root_ = fs::path(buf.data());
    fs::create_directories(work());
    fs::create_directories(home());
    fs::create_directories(io());
  }
  ~CliHarness() {
    if (std::getenv("MVCS_E2E_KEEP")) return;  // keep the sandbox for debugging
    std::error_code ec;
    // Make everything removable (tests may have made read-only files or dirs).
    for (auto it = fs::recursive_directory_iterator(root_, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      std::error_code e2;
      if (it->is_directory(e2) && !it->is_symlink(e2))
        fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, e2);
    }
    fs::remove_all(root_, ec);
  }
  CliHarness(const CliHarness&) = delete;
  CliHarness& operator=(const CliHarness&) = delete;

  const fs::path& root() const { return root_; }
  fs::path work() const { return root_ / "work"; }
  fs::path home() const { return root_ / "home"; }
  fs::path io() const { return root_ / "io"; }
  fs::path path(const std::string& rel) const { return rel.empty() ? work() : work() / rel; }

  // ---- running -------------------------------------------------------------------

  // Runs `mvcs ARGS...` in the work tree (or opts.cwd below it) and waits for it.
  CliResult run(const std::vector<std::string>& args, const CliOptions& opts = {}) {
    std::vector<std::string> argv{MVCS_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    Child c = spawn(argv, opts, "mvcs " + join(args));
    return finish(c, opts.timeout_seconds);
  }

  // Runs any program (argv[0] is a path) with the same environment rules.
  CliResult run_program(const std::vector<std::string>& argv, const CliOptions& opts = {}) {
    Child c = spawn(argv, opts, join(argv));
    return finish(c, opts.timeout_seconds);
  }

  // Runs `mvcs ARGS...` and records a test failure unless it exits 0.
  CliResult must(const std::vector<std::string>& args, const CliOptions& opts = {}) {
    CliResult r = run(args, opts);
    EXPECT_EQ(r.exit, 0) << r.describe();
    return r;
  }

  // Starts `mvcs ARGS...` without waiting (for kill and concurrency tests).
  Child start(const std::vector<std::string>& args, const CliOptions& opts = {}) {
    std::vector<std::string> argv{MVCS_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    return spawn(argv, opts, "mvcs " + join(args));
  }

  // Waits for a started child (killing it after `timeout_seconds`) and collects output.
  CliResult finish(Child& c, double timeout_seconds = 120) {
    CliResult r;
    r.command = c.command;
    auto started = std::chrono::steady_clock::now();
    if (c.pid > 0 && !c.reaped) {
      auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
      int delay_us = 200;
      for (;;) {
        pid_t w = waitpid(c.pid, &c.status, WNOHANG);
        if (w == c.pid) break;
        if (w < 0 && errno != EINTR) break;
        if (std::chrono::steady_clock::now() > deadline) {
          ::kill(c.pid, SIGKILL);
          waitpid(c.pid, &c.status, 0);
          r.timed_out = true;
          break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
        delay_us = std::min(delay_us * 2, 20000);
      }
      c.reaped = true;
    }
    if (WIFEXITED(c.status)) r.exit = WEXITSTATUS(c.status);
    else if (WIFSIGNALED(c.status)) r.signal = WTERMSIG(c.status);
    if (std::getenv("MVCS_E2E_TRACE"))  // e.g. MVCS_E2E_TRACE=1 ./mvcs_tests: time every command
      std::fprintf(stderr, "[e2e] %6.0f ms  %s\n",
                   std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count(),
                   c.command.substr(0, 160).c_str());
    r.out = read_whole_file(c.out_file);
    r.err = read_whole_file(c.err_file);
    std::error_code ec;
    fs::remove(c.out_file, ec);
    fs::remove(c.err_file, ec);
    return r;
  }

  // Sends `sig` to a started child that has not been reaped yet.
  static void signal_child(const Child& c, int sig) {
    if (c.pid > 0 && !c.reaped) ::kill(c.pid, sig);
  }

  // ---- files ---------------------------------------------------------------------

  // Copies MVCS_SHARED_DIR/data/SHARED_REL to DEST_REL in the work tree, writable.
  fs::path copy_shared(const std::string& shared_rel, const std::string& dest_rel) {
    return copy_in(shared_data(shared_rel), dest_rel);
  }
  // Copies any file into the work tree (its copy is writable: shared/ is read-only).
  fs::path copy_in(const fs::path& src, const std::string& dest_rel) {
    fs::path dst = path(dest_rel);
    if (dst.has_parent_path()) fs::create_directories(dst.parent_path());
    fs::copy_file(src, dst, fs::copy_options::overwrite_existing);
    fs::permissions(dst, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                             fs::perms::others_read);
    return dst;
  }
  void write(const std::string& rel, std::string_view bytes) const { write_whole_file(path(rel), bytes); }
  std::string read(const std::string& rel) const { return read_whole_file(path(rel)); }
  bool exists(const std::string& rel) const {
    std::error_code ec;
    return fs::exists(fs::symlink_status(path(rel), ec));
  }
  void remove(const std::string& rel) const {
    std::error_code ec;
    fs::remove(path(rel), ec);
  }

  // ---- mvcs helpers ----------------------------------------------------------------

  void init() {
    CliResult r = run({"init", "-q"});
    ASSERT_EQ(r.exit, 0) << r.describe();
  }

  // Parses `mvcs status --json` (records a failure and returns null on error).
  Json status_json() { return json_of({"status", "--json"}); }
  Json log_json(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"log", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return json_of(args);
  }
  Json json_of(const std::vector<std::string>& args) {
    CliResult r = run(args);
    EXPECT_EQ(r.exit, 0) << r.describe();
    try {
      return Json::parse(r.out);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "invalid JSON from " << r.describe() << "\n" << e.what();
      return Json();
    }
  }
  // Whether `status --json` shows nothing staged, unstaged or untracked.
  bool status_clean(std::string* why = nullptr) {
    Json s = status_json();
    bool clean = s.is_object() && s.at("staged").size() == 0 && s.at("unstaged").size() == 0 &&
                 s.at("untracked").size() == 0;
    if (!clean && why) *why = run({"status", "--json"}).out;
    return clean;
  }
  // Full commit ids from `log --json`, newest first.
  std::vector<std::string> commit_ids(const std::string& rev = "HEAD") {
    std::vector<std::string> ids;
    Json log = log_json({rev});
    if (!log.is_array()) return ids;
    for (const auto& c : log) ids.push_back(c.at("id").get<std::string>());
    return ids;
  }

  // Runs shared/tools/mesh_equal.py on two absolute paths.
  CliResult mesh_equal(const fs::path& a, const fs::path& b, bool exact_order = true) {
    std::vector<std::string> argv{python3(), shared_tool("mesh_equal.py").string(), a.string(), b.string()};
    if (exact_order) argv.push_back("--exact-order");
    return run_program(argv);
  }

  static std::string join(const std::vector<std::string>& args) {
    std::string s;
    for (const auto& a : args) {
      if (!s.empty()) s += ' ';
      bool quote = a.empty() || a.find_first_of(" \t\"'") != std::string::npos;
      s += quote ? "'" + (a.size() > 200 ? a.substr(0, 200) + "..." : a) + "'" : (a.size() > 200 ? a.substr(0, 200) + "..." : a);
    }
    return s;
  }

 private:
  std::vector<std::string> child_env(const CliOptions& opts) const {
    std::map<std::string, std::string> env;
    for (char** e = environ; e && *e; ++e) {
      std::string_view kv(*e);
      size_t eq = kv.find('=');
      if (eq == kv.npos) continue;
      std::string k(kv.substr(0, eq));
      if (k.rfind("MVCS_", 0) == 0 || k == "HOME") continue;
      env[k] = std::string(kv.substr(eq + 1));
    }
    env["HOME"] = home().string();
    env["MVCS_AUTHOR_NAME"] = kAuthorName;
    env["MVCS_AUTHOR_EMAIL"] = kAuthorEmail;
    env["MVCS_AUTHOR_DATE"] = kAuthorDate;
    for (const auto& [k, v] : opts.env) env[k] = v;
    for (const auto& k : opts.unset_env) env.erase(k);
    std::vector<std::string> out;
    for (const auto& [k, v] : env) out.push_back(k + "=" + v);
    return out;
  }

  Child spawn(const std::vector<std::string>& argv_s, const CliOptions& opts, const std::string& command) {
    Child c;
    c.command = command;
    int n = counter_++;
    c.out_file = (io() / ("out." + std::to_string(n))).string();
    c.err_file = (io() / ("err." + std::to_string(n))).string();
    std::string in_file;
    if (!opts.stdin_data.empty()) {
      in_file = (io() / ("in." + std::to_string(n))).string();
      write_whole_file(in_file, opts.stdin_data);
    }
    std::string cwd = (opts.cwd.empty() ? work() : work() / opts.cwd).string();

    // Everything the child needs is prepared before fork: it only makes async-signal-safe calls.
    std::vector<std::string> env_s = child_env(opts);
    std::vector<char*> argv, envp;
    for (const auto& a : argv_s) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (const auto& e : env_s) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    const char* in_path = in_file.empty() ? "/dev/null" : in_file.c_str();
    struct rlimit lim{};
    lim.rlim_cur = lim.rlim_max = rlim_t(opts.address_space);

    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      int in = ::open(in_path, O_RDONLY);
      int out = ::open(c.out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      int err = ::open(c.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0 || err < 0) _exit(127);
      dup2(in, 0);
      dup2(out, 1);
      dup2(err, 2);
      if (::chdir(cwd.c_str()) != 0) _exit(126);
      if (opts.address_space) setrlimit(RLIMIT_AS, &lim);
      execve(argv[0], argv.data(), envp.data());
      _exit(127);
    }
    c.pid = pid;
    return c;
  }

  fs::path root_;
  int counter_ = 0;
};

// Lists files in a shared data directory whose extension is one of `exts` (".obj"...),
// sorted by name.
inline std::vector<fs::path> shared_files(const std::string& dir_rel, const std::vector<std::string>& exts) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(shared_data(dir_rel))) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (std::find(exts.begin(), exts.end(), ext) != exts.end()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every `step`-th element of `v` (always including the first and the last).
template <class T>
std::vector<T> sample_every(const std::vector<T>& v, size_t step) {
  std::vector<T> out;
  for (size_t i = 0; i < v.size(); i += step) out.push_back(v[i]);
  if (!v.empty() && (out.empty() || out.back() != v.back())) out.push_back(v.back());
  return out;
}

}  // namespace mvcs::test
