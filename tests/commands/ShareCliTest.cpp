// Sharing end to end through the CLI: two workstations and a bare hub over ssh (MVCS_SSH
// pointing at a script that runs the remote command here, as git's test suite does), the
// refusals that must happen before ssh ever runs, the daemon with concurrent clients,
// tokens and root confinement, and transfers killed with SIGKILL halfway through.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

std::string boxship_rel(int step) {
  char name[64];
  std::snprintf(name, sizeof name, "workflows/boxship/%04d.obj", step);
  return name;
}

class ShareCli : public ::testing::Test {
 protected:
  // `mvcs` on PATH for the scripts, which run "mvcs serve --stdio PATH".
  CliOptions env(const std::string& cwd = "", std::vector<std::pair<std::string, std::string>> extra = {}) {
    CliOptions o;
    o.cwd = cwd;
    o.env = {{"PATH", fs::path(MVCS_BINARY).parent_path().string() + ":/usr/bin:/bin"}, {"MVCS_SSH", ssh_.string()}};
    for (auto& e : extra) o.env.push_back(e);
    o.timeout_seconds = 60;
    return o;
  }
  CliResult in(const std::string& cwd, const std::vector<std::string>& args,
               std::vector<std::pair<std::string, std::string>> extra = {}) {
    return h_.run(args, env(cwd, std::move(extra)));
  }
  CliResult must_in(const std::string& cwd, const std::vector<std::string>& args,
                    std::vector<std::pair<std::string, std::string>> extra = {}) {
    CliResult r = in(cwd, args, std::move(extra));
    EXPECT_EQ(r.exit, 0) << r.describe();
    return r;
  }
  // Writes an executable script into root/bin.
  fs::path script(const std::string& name, const std::string& body) {
    fs::path p = h_.root() / "bin" / name;
    write_whole_file(p, "#!/bin/sh\n" + body);
    fs::permissions(p, fs::perms::owner_all);
    return p;
  }
  void commit_steps(const std::string& repo, int from, int to, int stride = 1) {
    for (int s = from; s < to; s += stride) {
      h_.copy_shared(boxship_rel(s), repo + "/ship.obj");
      must_in(repo, {"add", "ship.obj"});
      must_in(repo, {"commit", "-q", "-m", "step " + std::to_string(s)});
    }
  }
  // What must not change when a transfer dies: refs, history, objects, soundness.
  std::string state(const std::string& repo) {
    std::string s = in(repo, {"branch", "-a"}).out + in(repo, {"log", "--oneline", "--all"}).out;
    CliResult f = in(repo, {"fsck"});
    EXPECT_EQ(f.exit, 0) << f.describe();
    return s + f.out;
  }
  bool mesh_equal_files(const fs::path& a, const fs::path& b) {
    CliResult r = h_.mesh_equal(a, b);
    EXPECT_EQ(r.exit, 0) << r.describe();
    return r.exit == 0;
  }
  std::string ssh_log() { return read_whole_file(h_.root() / "ssh.log"); }

  void SetUp() override {
    // Logs each argument in brackets, then runs the remote command here.
    ssh_ = script("fake-ssh", "for a in \"$@\"; do printf '[%s]' \"$a\" >> " + (h_.root() / "ssh.log").string() +
                                  "; done; echo >> " + (h_.root() / "ssh.log").string() +
                                  "\nif [ \"$1\" = -p ]; then shift 2; fi\nshift\nexec /bin/sh -c \"$1\"\n");
  }

  CliHarness h_;
  fs::path ssh_;
};

TEST_F(ShareCli, TwoWorkstationsShareThroughABareHubOverSsh) {
  std::string hub = h_.path("hub.mvcs").string();
  must_in("", {"init", "-q", "--bare", "hub.mvcs"});
  must_in("", {"init", "-q", "alice"});
  commit_steps("alice", 0, 3);
  must_in("alice", {"remote", "add", "origin", "localhost:" + hub});
  CliResult v = must_in("alice", {"remote", "-v"});
  EXPECT_TRUE(contains(v.out, "origin\tlocalhost:" + hub + " (fetch)")) << v.out;
  CliResult p = must_in("alice", {"push", "-u", "origin", "main"});
  EXPECT_TRUE(contains(p.err, "[new branch]")) << p.err;
  // The remote command is one argument, its path shell-quoted; the port goes as -p.
  EXPECT_TRUE(contains(ssh_log(), "[localhost][mvcs serve --stdio '" + hub + "']")) << ssh_log();

  must_in("", {"clone", "-q", "ssh://bob@localhost:2222" + hub, "bob"});
  EXPECT_TRUE(contains(ssh_log(), "[-p][2222][bob@localhost][mvcs serve --stdio '" + hub + "']")) << ssh_log();
  EXPECT_TRUE(mesh_equal_files(h_.path("bob/ship.obj"), shared_data(boxship_rel(2))));
  EXPECT_EQ(must_in("bob", {"branch", "-r"}).out, "  origin/main\n");
  EXPECT_EQ(must_in("bob", {"branch", "-a"}).out, "* main\n  remotes/origin/main\n");

  commit_steps("bob", 3, 5);
  must_in("bob", {"push"});
  CliResult pull = must_in("alice", {"pull"});
  EXPECT_TRUE(contains(pull.out, "Fast-forward")) << pull.out;
  EXPECT_TRUE(mesh_equal_files(h_.path("alice/ship.obj"), shared_data(boxship_rel(4))));
  EXPECT_TRUE(contains(must_in("alice", {"pull"}).out, "Already up to date."));
  EXPECT_EQ(must_in("alice", {"log", "--oneline"}).out, must_in("bob", {"log", "--oneline"}).out);

  // Diverged: push refused (non-fast-forward); pull merges, here stopping on a conflict
  // (both edited one part of the ship), and `merge --abort` puts everything back.
  commit_steps("alice", 10, 11);
  commit_steps("bob", 20, 21);
  must_in("bob", {"push"});
  CliResult rej = in("alice", {"push"});
  EXPECT_EQ(rej.exit, kExitError) << rej.describe();
  EXPECT_TRUE(contains(rej.err, "[rejected]")) << rej.err;
  CliResult merged = in("alice", {"pull"});
  EXPECT_EQ(merged.exit, 1) << merged.describe();
  EXPECT_TRUE(contains(merged.out, "CONFLICT (mesh)")) << merged.out;
  EXPECT_TRUE(contains(must_in("alice", {"status"}).out, "You are merging remote-tracking branch 'origin/main'"));
  must_in("alice", {"merge", "--abort"});
  EXPECT_TRUE(contains(must_in("alice", {"status"}).out, "nothing to commit")) << "abort left changes";
  EXPECT_TRUE(mesh_equal_files(h_.path("alice/ship.obj"), shared_data(boxship_rel(10))));
  // Pushing to the checked-out branch of a non-bare repository is refused.
  CliResult co = in("alice", {"push", h_.path("bob").string(), "main", "--force"});
  EXPECT_EQ(co.exit, kExitError);
  EXPECT_TRUE(contains(co.err, "checked-out branch")) << co.err;
  for (std::string r : {"alice", "bob", "hub.mvcs"}) EXPECT_EQ(in(r, {"fsck", "-q"}).exit, 0) << r;

  // No upstream: pull says how to set one.
  must_in("", {"init", "-q", "carol"});
  commit_steps("carol", 0, 1);
  CliResult nu = in("carol", {"pull"});
  EXPECT_EQ(nu.exit, kExitError);
  EXPECT_TRUE(contains(nu.err, "There is no tracking information")) << nu.err;
}

TEST_F(ShareCli, StrangeHostsPathsAndNewlinesAreRefusedBeforeSshRuns) {
  must_in("", {"init", "-q", "a"});
  for (std::string url : {"ssh://-oProxyCommand=touch${IFS}pwned/repo", "-oProxyCommand=x:repo", "host:-repo",
                          "user@-host:repo", "host:re\npo", "ssh://host/repo\n-oProxyCommand=x"}) {
    CliResult c = in("", {"clone", url, "dest"});
    EXPECT_EQ(c.exit, kExitError) << c.describe();
    CliResult r = in("a", {"remote", "add", "evil", url});
    EXPECT_EQ(r.exit, kExitError) << r.describe();
  }
  CliResult f = in("a", {"fetch", "host:-x"});
  EXPECT_EQ(f.exit, kExitError);
  EXPECT_TRUE(contains(f.err, "blocked")) << f.err;
  EXPECT_EQ(ssh_log(), "") << "ssh ran";
  EXPECT_FALSE(h_.exists("pwned"));
  EXPECT_FALSE(h_.exists("dest"));
}

class Daemon {
 public:
  Daemon(CliHarness& h, const CliOptions& o, const std::vector<std::string>& extra) : h_(h) {
    std::vector<std::string> args{"daemon", "--listen", "127.0.0.1:0", "--root", h.path("served").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    CliOptions opts = o;
    opts.timeout_seconds = 120;
    child_ = h.start(args, opts);
    for (int i = 0; i < 500 && port_ == 0; ++i) {
      std::string err = read_whole_file(child_.err_file);
      auto at = err.find("listening on 127.0.0.1:");
      if (at != std::string::npos) port_ = std::atoi(err.c_str() + at + 23);
      else std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_NE(port_, 0) << read_whole_file(child_.err_file);
  }
  ~Daemon() {
    CliHarness::signal_child(child_, SIGTERM);
    h_.finish(child_, 10);
  }
  std::string url(const std::string& path) const { return "mvcs://127.0.0.1:" + std::to_string(port_) + "/" + path; }
  int port() const { return port_; }

 private:
  CliHarness& h_;
  Child child_;
  int port_ = 0;
};

TEST_F(ShareCli, DaemonServesConcurrentClientsWithTokensInsideItsRoot) {
  must_in("", {"init", "-q", "--bare", "served/team/ship.mvcs"});
  must_in("", {"init", "-q", "--bare", "outside.mvcs"});
  must_in("", {"init", "-q", "a"});
  commit_steps("a", 0, 12, 3);
  must_in("a", {"push", h_.path("served/team/ship.mvcs").string(), "main"});
  write_whole_file(h_.path("token"), "s3cret\n");
  fs::create_directory_symlink(h_.path("outside.mvcs"), h_.path("served/link"));
  // Red team (issue 14, item 5): a directory inside the root whose .mvcs, or a bare
  // repository whose store file, is a symlink to a repository outside.
  must_in("", {"init", "-q", "outside-work"});
  fs::create_directories(h_.path("served/sneaky"));
  fs::create_directory_symlink(h_.path("outside-work/.mvcs"), h_.path("served/sneaky/.mvcs"));
  fs::create_directories(h_.path("served/sneaky2.mvcs"));
  fs::copy_file(h_.path("outside.mvcs/config"), h_.path("served/sneaky2.mvcs/config"));
  fs::create_symlink(h_.path("outside.mvcs/data.mdb"), h_.path("served/sneaky2.mvcs/data.mdb"));

  Daemon d(h_, env(), {"--allow-push", "--token-file", h_.path("token").string()});
  // A client that sends garbage and one that hangs up early harm nobody.
  for (const char* junk : {"\x00\x00\x10\x00garbage", "GET / HTTP/1.0\r\n\r\n"}) {
    int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(uint16_t(d.port()));
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
    (void)!::write(fd, junk, 20);
    ::close(fd);
  }
  // Concurrent clones.
  std::vector<Child> clones;
  for (int i = 0; i < 4; ++i)
    clones.push_back(h_.start({"clone", "-q", d.url("team/ship.mvcs"), "c" + std::to_string(i)}, env()));
  for (auto& c : clones) {
    CliResult r = h_.finish(c, 60);
    EXPECT_EQ(r.exit, 0) << r.describe();
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(mesh_equal_files(h_.path("c" + std::to_string(i) + "/ship.obj"), shared_data(boxship_rel(9))));
    EXPECT_EQ(in("c" + std::to_string(i), {"fsck", "-q"}).exit, 0);
  }
  // The daemon's processes opened the store for many readers (a work-tree command made
  // its lock table with LMDB's default 126 slots); gc gives the default back (at the end).
  EXPECT_GT(fs::file_size(h_.path("served/team/ship.mvcs/lock.mdb")), 32000u);

  // Pushes need the token.
  commit_steps("c0", 20, 21);
  CliResult none = in("c0", {"push"});
  EXPECT_EQ(none.exit, kExitError);
  EXPECT_TRUE(contains(none.err, "token")) << none.err;
  CliResult wrong = in("c0", {"push"}, {{"MVCS_TOKEN", "guess"}});
  EXPECT_EQ(wrong.exit, kExitError);
  EXPECT_TRUE(contains(wrong.err, "token")) << wrong.err;
  must_in("c0", {"push"}, {{"MVCS_TOKEN", "s3cret"}});
  write_whole_file(h_.path("mytoken"), "s3cret");
  commit_steps("c0", 21, 22);
  must_in("c0", {"push", "--token-file", h_.path("mytoken").string()});
  CliResult pulled = must_in("c1", {"pull"});
  EXPECT_TRUE(contains(pulled.out, "Fast-forward")) << pulled.describe();

  // Confined to the root: no "..", no symlink out, nothing that is not there.
  for (auto [path, why] : std::vector<std::pair<std::string, std::string>>{
           {"../outside.mvcs", "leaves"}, {"team/../../outside.mvcs", "leaves"}, {"link", "leaves"},
           {"sneaky", "leaves"}, {"sneaky2.mvcs", "leaves"},
           {"team/missing", "no repository"}}) {
    CliResult r = in("", {"clone", d.url(path), "x"});
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, why)) << path << ": " << r.err;
  }
  EXPECT_FALSE(h_.exists("x"));
  CliResult sneaky_push = in("c0", {"push", d.url("sneaky"), "main:planted"}, {{"MVCS_TOKEN", "s3cret"}});
  EXPECT_EQ(sneaky_push.exit, kExitError) << sneaky_push.describe();
  EXPECT_TRUE(contains(sneaky_push.err, "leaves")) << sneaky_push.err;
  EXPECT_FALSE(contains(in("outside-work", {"branch"}).out, "planted")) << "a push through the symlink reached outside";

  // A daemon without --allow-push is read-only, token or not.
  Daemon ro(h_, env(), {});
  commit_steps("c1", 30, 31);
  CliResult rp = in("c1", {"push", ro.url("team/ship.mvcs"), "main"}, {{"MVCS_TOKEN", "s3cret"}});
  EXPECT_EQ(rp.exit, kExitError);
  EXPECT_TRUE(contains(rp.err, "does not accept pushes")) << rp.err;
  must_in("", {"clone", "-q", ro.url("team/ship.mvcs"), "c9"});
  EXPECT_EQ(in("served/team/ship.mvcs", {"fsck", "-q"}).exit, 0);
  must_in("served/team/ship.mvcs", {"gc", "-q"});
  EXPECT_LT(fs::file_size(h_.path("served/team/ship.mvcs/lock.mdb")), 9000u);
}

TEST_F(ShareCli, KilledFetchAndPushLeaveBothRepositoriesAsTheyWere) {
  must_in("", {"init", "-q", "--bare", "hub.mvcs"});
  std::string hub = h_.path("hub.mvcs").string();
  must_in("", {"init", "-q", "a"});
  commit_steps("a", 0, 2);
  must_in("a", {"remote", "add", "origin", hub});
  must_in("a", {"push", "-u", "origin", "main"});
  must_in("", {"clone", "-q", hub, "b"});
  commit_steps("a", 2, 40);  // a pack of well over the bytes let through below
  fs::path mark = h_.root() / "mark", pidfile = h_.root() / "server.pid";

  // Mid-push: the server gets the first 3000 bytes, then nothing; both sides are killed.
  // (dd bs=1 passes bytes on at once, where head would hold them in its stdio buffer.)
  fs::path slow_in = script("slow-in", "if [ \"$1\" = -p ]; then shift 2; fi\nshift\n"
                                       "{ dd bs=1 count=3000 2>/dev/null; touch " + mark.string() + "; sleep 5; } | /bin/sh -c \"exec $1\" &\n"
                                       "echo $! > " + pidfile.string() + "\nwait\n");
  std::string hub_before = state("hub.mvcs"), a_before = state("a");
  CliOptions o = env("a", {{"MVCS_SSH", slow_in.string()}});
  Child push = h_.start({"push", "localhost:" + hub, "main"}, o);
  for (int i = 0; i < 1000 && !fs::exists(mark); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(mark));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  pid_t server = std::atoi(read_whole_file(pidfile).c_str());
  ASSERT_GT(server, 0);
  ::kill(server, SIGKILL);
  CliHarness::signal_child(push, SIGKILL);
  h_.finish(push, 10);
  EXPECT_EQ(state("hub.mvcs"), hub_before);
  EXPECT_EQ(state("a"), a_before);

  // Mid-fetch: the client gets the first 3000 bytes of the answer and is killed.
  must_in("a", {"push"});
  fs::remove(mark);
  fs::path slow_out = script("slow-out", "if [ \"$1\" = -p ]; then shift 2; fi\nshift\n"
                                         "/bin/sh -c \"$1\" | { dd bs=1 count=3000 2>/dev/null; touch " + mark.string() + "; sleep 5; }\n");
  must_in("b", {"remote", "add", "slow", "localhost:" + hub});
  std::string b_before = state("b");
  hub_before = state("hub.mvcs");
  Child fetch = h_.start({"fetch", "slow"}, env("b", {{"MVCS_SSH", slow_out.string()}}));
  for (int i = 0; i < 1000 && !fs::exists(mark); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(mark));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  CliHarness::signal_child(fetch, SIGKILL);
  CliResult killed = h_.finish(fetch, 10);
  EXPECT_EQ(killed.signal, SIGKILL) << killed.describe();
  EXPECT_EQ(state("b"), b_before);
  EXPECT_EQ(state("hub.mvcs"), hub_before);
  // And the same fetch, not interrupted, then works.
  must_in("b", {"fetch", "slow"});
  EXPECT_NE(state("b"), b_before);
}

// A TCP client of the daemon from source address `from` (any 127/8 address is this host).
int connect_from(const char* from, int port) {
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in src{};
  src.sin_family = AF_INET;
  ::inet_pton(AF_INET, from, &src.sin_addr);
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&src), sizeof src), 0) << std::strerror(errno);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(uint16_t(port));
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0) << std::strerror(errno);
  return fd;
}

// What the daemon sent on `fd` so far (without waiting), and whether it closed it.
std::pair<std::string, bool> received(int fd) {
  std::string got;
  char buf[4096];
  for (;;) {
    ssize_t n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) {
      got.append(buf, size_t(n));
      continue;
    }
    return {got, n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)};
  }
}

// Red team (issue 14, item 7): slowloris. Clients that trickle their greeting a byte at a
// time once held every slot for as long as they liked (--timeout is per read). Now one
// address gets at most --max-per-address slots, and a request that outlasts
// --request-timeout is dropped however steadily its bytes come.
TEST_F(ShareCli, DaemonDropsTricklingClientsAndLimitsEachAddress) {
  must_in("", {"init", "-q", "--bare", "served/ship.mvcs"});
  must_in("", {"init", "-q", "a"});
  commit_steps("a", 0, 1);
  must_in("a", {"push", h_.path("served/ship.mvcs").string(), "main"});
  Daemon d(h_, env(), {"--max-clients", "4", "--max-per-address", "2", "--request-timeout", "2", "--timeout", "60"});
  const std::string hello = "mvcs-daemon 1 ship.mvcs";
  std::string frame = {0, 0, 0, char(hello.size() + 1), 'T'};
  frame += hello;
  std::vector<int> slow;
  for (int i = 0; i < 4; ++i) slow.push_back(connect_from("127.0.0.2", d.port()));
  auto started = std::chrono::steady_clock::now();
  Child clone = h_.start({"clone", "-q", d.url("ship.mvcs"), "b"}, env());  // from 127.0.0.1
  std::vector<bool> closed(slow.size(), false);
  std::vector<std::string> said(slow.size());
  for (size_t byte = 0; byte < frame.size(); ++byte) {
    for (size_t i = 0; i < slow.size(); ++i) {
      auto [got, gone] = received(slow[i]);
      said[i] += got;
      if (gone && !closed[i]) closed[i] = true;
      if (!closed[i]) (void)::send(slow[i], &frame[byte], 1, MSG_NOSIGNAL);
    }
    if (std::all_of(closed.begin(), closed.end(), [](bool c) { return c; })) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  CliResult r = h_.finish(clone, 60);
  EXPECT_EQ(r.exit, 0) << "a client from another address was turned away\n" << r.describe();
  int limited = 0, dropped = 0;
  for (size_t i = 0; i < slow.size(); ++i) {
    EXPECT_TRUE(closed[i]) << "slow client " << i << " still held its slot after " << took << " s";
    limited += contains(said[i], "too many connections from 127.0.0.2");
    dropped += contains(said[i], "the request took longer than the server allows");
    ::close(slow[i]);
  }
  EXPECT_EQ(limited, 2);
  EXPECT_EQ(dropped, 2);
  EXPECT_LT(took, 5.0) << "the trickling clients were dropped late";
  EXPECT_TRUE(mesh_equal_files(h_.path("b/ship.obj"), shared_data(boxship_rel(0))));
}

}  // namespace
}  // namespace mvcs::test
