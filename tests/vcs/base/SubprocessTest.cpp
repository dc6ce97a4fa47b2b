// Subprocess: no shell, arguments as given, environment and directory, pipes both ways,
// exit status and signals, a child that stops reading, a program that cannot start.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "vcs/base/Error.h"
#include "vcs/base/Subprocess.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) out.append(buf, size_t(n));
  ::close(fd);
  return out;
}

SpawnOptions shell(const std::string& script) {
  SpawnOptions o;
  o.argv = {"/bin/sh", "-c", script, "sh"};
  return o;
}

TEST(Subprocess, PipesBothWaysAndExitStatus) {
  SpawnOptions o = shell("tr a-z A-Z; exit 3");
  o.in = o.out = ChildStream::Pipe;
  Subprocess p(o);
  int out = p.take_stdout();
  EXPECT_TRUE(p.feed_stdin("hello mesh\n"));
  EXPECT_EQ(read_all(out), "HELLO MESH\n");
  EXPECT_EQ(p.wait(), 3);
  EXPECT_EQ(p.wait(), 3);  // the same status again
}

TEST(Subprocess, ArgumentsReachTheProgramAsGiven) {
  SpawnOptions o;
  o.argv = {"printf", "[%s]", "a b", "$HOME", "'q'"};  // looked up in PATH, no shell expansion
  o.out = ChildStream::Pipe;
  Subprocess p(o);
  EXPECT_EQ(read_all(p.take_stdout()), "[a b][$HOME]['q']");
  EXPECT_EQ(p.wait(), 0);
}

TEST(Subprocess, EnvironmentAddedAndDirectorySet) {
  fs::path dir = fs::temp_directory_path() / ("mvcs-subprocess-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  SpawnOptions o = shell("printf '%s|%s|' \"$MVCS_TEST_VALUE\" \"$PWD\"; test -n \"$PATH\" && echo path");
  o.env = {{"MVCS_TEST_VALUE", "x y"}};
  o.cwd = dir;
  o.out = ChildStream::Pipe;
  Subprocess p(o);
  EXPECT_EQ(read_all(p.take_stdout()), "x y|" + fs::canonical(dir).string() + "|path\n");
  EXPECT_EQ(p.wait(), 0);
  fs::remove_all(dir);
}

TEST(Subprocess, NullStdinReadsNothing) {
  SpawnOptions o = shell("wc -c | tr -d ' '");
  o.in = ChildStream::Null;
  o.out = ChildStream::Pipe;
  Subprocess p(o);
  EXPECT_EQ(read_all(p.take_stdout()), "0\n");
  EXPECT_EQ(p.wait(), 0);
}

TEST(Subprocess, ChildThatStopsReadingDoesNotKillUs) {
  SpawnOptions o = shell("exit 0");
  o.in = ChildStream::Pipe;
  Subprocess p(o);
  ::usleep(100 * 1000);  // let it exit first
  EXPECT_FALSE(p.feed_stdin(std::string(1 << 20, 'x')));
  EXPECT_EQ(p.wait(), 0);
}

TEST(Subprocess, KilledBySignal) {
  Subprocess p(shell("kill -TERM $$"));
  EXPECT_EQ(p.wait(), 128 + SIGTERM);
}

TEST(Subprocess, ProgramThatCannotStartRaisesIo) {
  SpawnOptions o;
  o.argv = {"/nonexistent/mvcs-no-such-program"};
  o.what = "the test program";
  try {
    Subprocess p(o);
    FAIL() << "spawned a program that does not exist";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_EQ(std::string(e.what()), "cannot run the test program: No such file or directory");
  }
}

}  // namespace
}  // namespace mvcs::vcs
