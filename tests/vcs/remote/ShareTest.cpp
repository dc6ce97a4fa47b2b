// Sharing through the library: repositories exchanging branches over local paths, the
// receiver's checks against a malicious server, compare-and-swap pushes, and the size of
// a one-vertex edit on the wire.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "objects/ContentHash.h"
#include "objects/MeshSnapshot.h"
#include "vcs/ops/Add.h"
#include "vcs/ops/Checkout.h"
#include "vcs/remote/Clone.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/base/Error.h"
#include "vcs/remote/Fetch.h"
#include "vcs/ops/Fsck.h"
#include "vcs/ops/Merge.h"
#include "vcs/remote/Protocol.h"
#include "vcs/remote/Pull.h"
#include "vcs/remote/Push.h"
#include "vcs/ops/Reset.h"
#include "vcs/remote/Remotes.h"
#include "vcs/remote/RemoteUrl.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/remote/Serve.h"
#include "tests/SharedData.h"
#include "tests/vcs/remote/FakeServer.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;
using objects::ObjectId;
using test::boxship;

class Share : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("mvcs-share-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Serves `hub` (vcs::serve) on one end of a socket pair in `server`; returns the other
  // end for the test to play the client on. The caller joins `server`.
  static int serve_in_thread(Repository& hub, std::thread& server) {
    int sv[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    server = std::thread([&hub, fd = sv[1]] {
      FdChannel ch(fd, fd);
      try {
        serve(hub, ch, ServeOptions{});
      } catch (...) {
      }
    });
    return sv[0];
  }

  static ObjectId commit(Repository& repo, const std::string& msg) {
    CommitOptions o;
    o.message = msg;
    o.author = o.committer = {"Tester", "t@example.com", 1700000000, 0};
    o.all = true;
    return create_commit(repo, o).id;
  }
  // Writes boxship step `step` as `path` in `repo`'s work tree, stages and commits it.
  static ObjectId commit_step(Repository& repo, int step, const std::string& path = "ship.obj") {
    fs::copy_file(boxship(step), repo.work_tree() / path, fs::copy_options::overwrite_existing);
    add(repo, {path});
    return commit(repo, "step " + std::to_string(step));
  }
  static std::optional<ObjectId> ref(Repository& repo, const std::string& name) {
    RepoTransaction t(repo, false);
    return t.refs.resolve(name);
  }
  static size_t stored_objects(Repository& repo) {
    size_t n = 0;
    auto txn = repo.begin(false);
    txn->scan(Table::Objects, "", [&](std::string_view, std::string_view) { return ++n, true; });
    return n;
  }
  static void expect_sound(Repository& repo) {
    FsckReport r = fsck(repo);
    EXPECT_TRUE(r.problems.empty()) << repo.dir() << ": " << (r.problems.empty() ? "" : r.problems.front());
  }
  static ObjectId content_of_file(const fs::path& p) { return objects::mesh_content_id(test::load_mesh(p)); }

  fs::path root_;
  ConnectOptions connect_;
};

TEST_F(Share, ThreeRepositoriesExchangeBranchesThroughABareHub) {
  Repository hub = Repository::init_bare(root_ / "hub.mvcs");
  EXPECT_TRUE(hub.bare());
  Repository a = Repository::init(root_ / "a");
  for (int s = 0; s < 4; ++s) commit_step(a, s * 10);
  add_remote(a, "origin", (root_ / "hub.mvcs").string());
  PushResult p = push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  EXPECT_EQ(p.refs.size(), 1u);
  EXPECT_GT(p.pack.objects, 8u);
  EXPECT_EQ(ref(hub, "refs/heads/main"), ref(a, "HEAD"));
  EXPECT_EQ(ref(a, "refs/remotes/origin/main"), ref(a, "HEAD"));

  // B clones, works on main and on a branch, and pushes both.
  CloneResult cb = clone((root_ / "hub.mvcs").string(), root_ / "b", false, connect_);
  EXPECT_EQ(cb.branch, "main");
  Repository b = Repository::open(root_ / "b");
  EXPECT_EQ(content_of_file(root_ / "b/ship.obj"), content_of_file(boxship(30)));
  auto up = upstream_of(b, "main");
  ASSERT_TRUE(up);
  EXPECT_EQ(up->remote, "origin");
  EXPECT_EQ(up->merge_ref, "refs/heads/main");
  ObjectId b1 = commit_step(b, 40);
  PushResult pb = push(b, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  // Only what the hub lacks travels: one commit, one tree, one delta.
  EXPECT_EQ(pb.pack.objects, 3u);

  // A pulls (with the upstream `push -u` would set): a fast-forward that rewrites its work file.
  set_upstream(a, "main", {"origin", "refs/heads/main"});
  PullResult pa = pull(a, std::nullopt, std::nullopt, connect_, {});
  EXPECT_EQ(pa.integrated.kind, MergeResult::Kind::FastForward);
  EXPECT_EQ(ref(a, "HEAD"), b1);
  EXPECT_EQ(content_of_file(root_ / "a/ship.obj"), content_of_file(boxship(40)));
  // ... and again: nothing to do.
  EXPECT_EQ(pull(a, std::nullopt, std::nullopt, connect_, {}).integrated.kind, MergeResult::Kind::UpToDate);

  // A third repository sees B's main, and after a fetch A's side branch.
  {
    RepoTransaction t(a, true);
    t.refs.update("refs/heads/side", *ref(a, "HEAD"), std::nullopt);
    t.commit();
  }
  push(a, "origin", {{"refs/heads/side", "refs/heads/side", false}}, false, connect_);
  CloneResult cc = clone((root_ / "hub.mvcs").string(), root_ / "c", false, connect_);
  Repository c = Repository::open(root_ / "c");
  auto tracking = list_remote_branches(c);
  ASSERT_EQ(tracking.size(), 2u);
  EXPECT_EQ(tracking[0].first, "origin/main");
  EXPECT_EQ(tracking[1].first, "origin/side");
  EXPECT_EQ(ref(c, "HEAD"), b1);
  for (Repository* r : {&hub, &a, &b, &c}) expect_sound(*r);
}

TEST_F(Share, PushRefusesNonFastForwardUnlessForcedAndTheCheckedOutBranch) {
  Repository a = Repository::init(root_ / "a");
  ObjectId base = commit_step(a, 0);
  Repository::init_bare(root_ / "hub");
  add_remote(a, "origin", (root_ / "hub").string());
  push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  clone((root_ / "hub").string(), root_ / "b", false, connect_);
  Repository b = Repository::open(root_ / "b");
  ObjectId theirs = commit_step(b, 1);
  push(b, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  ObjectId mine = commit_step(a, 2);  // diverged from theirs

  try {
    push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
    FAIL() << "a push over unknown work must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fetch first"), std::string::npos) << e.what();
  }
  fetch(a, "origin", connect_);
  try {
    push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
    FAIL() << "a non-fast-forward push must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-fast-forward"), std::string::npos) << e.what();
  }
  // Pull merges a diverged branch: a merge commit, or a merge in progress on conflicts,
  // which abort_merge undoes.
  MergeOptions merge;
  merge.author = merge.committer = objects::Signature{"A", "a@example.com", 1700000000, 0};
  MergeResult pulled = pull(a, std::string("origin"), std::string("main"), connect_, merge).integrated;
  ASSERT_TRUE(pulled.kind == MergeResult::Kind::Merged || pulled.kind == MergeResult::Kind::Conflicted);
  EXPECT_EQ(pulled.base, base);
  if (pulled.kind == MergeResult::Kind::Merged) {
    RepoTransaction t(a, false);
    EXPECT_EQ(t.store.commit(*pulled.commit).parents, (std::vector<ObjectId>{mine, theirs}));
    reset(a, mine.hex(), ResetMode::Hard);
  } else {
    abort_merge(a);
  }
  EXPECT_EQ(ref(a, "HEAD"), mine);
  Repository hub = Repository::open_at(root_ / "hub");
  EXPECT_EQ(ref(hub, "refs/heads/main"), theirs);
  push(a, "origin", {{"refs/heads/main", "refs/heads/main", true}}, false, connect_);
  EXPECT_EQ(ref(hub, "refs/heads/main"), mine);

  // b has main checked out: a push there is refused; to another branch it is fine.
  try {
    push(a, (root_ / "b").string(), {{"refs/heads/main", "refs/heads/main", true}}, false, connect_);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("checked-out branch"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ref(b, "refs/heads/main"), theirs);
  push(a, (root_ / "b").string(), {{"refs/heads/main", "refs/heads/from-a", false}}, false, connect_);
  EXPECT_EQ(ref(b, "refs/heads/from-a"), mine);
  for (Repository* r : {&a, &b, &hub}) expect_sound(*r);
}

TEST_F(Share, PullWithoutUpstreamSaysHowToSetOne) {
  Repository a = Repository::init(root_ / "a");
  commit_step(a, 0);
  try {
    pull(a, std::nullopt, std::nullopt, connect_, {});
    FAIL();
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("no tracking information"), std::string::npos) << m;
    EXPECT_NE(m.find("branch.main.merge"), std::string::npos) << m;
    EXPECT_NE(m.find("push -u origin main"), std::string::npos) << m;
  }
}

TEST_F(Share, RemoteUrlsAndTheirRefusals) {
  auto u = parse_remote_url("alice@host.example:repos/ship");
  EXPECT_EQ(u.kind, RemoteUrl::Kind::Ssh);
  EXPECT_EQ(u.user, "alice");
  EXPECT_EQ(u.host, "host.example");
  EXPECT_EQ(u.path, "repos/ship");
  u = parse_remote_url("ssh://host:2222/srv/ship");
  EXPECT_EQ(u.kind, RemoteUrl::Kind::Ssh);
  EXPECT_EQ(u.port, 2222);
  EXPECT_EQ(u.path, "/srv/ship");
  u = parse_remote_url("mvcs://127.0.0.1:9000/team/ship");
  EXPECT_EQ(u.kind, RemoteUrl::Kind::Daemon);
  EXPECT_EQ(u.port, 9000);
  EXPECT_EQ(u.path, "team/ship");
  EXPECT_EQ(parse_remote_url("file:///srv/ship").path, "/srv/ship");
  EXPECT_EQ(parse_remote_url("./a:b").kind, RemoteUrl::Kind::Local);  // '/' before ':' is a path
  for (std::string bad : {"-oProxyCommand=x:path", "host:-path", "ssh://-oProxyCommand=x/p", "u@-h:p",
                          "host:pa\nth", "ssh://host/p\r", "/local/pa\nth"}) {
    try {
      parse_remote_url(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Refused) << bad << ": " << e.what();
    }
  }
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
}


TEST_F(Share, MaliciousServerCannotSlipInBadObjects) {
  // The real history the fake server draws from.
  Repository src = Repository::init(root_ / "src");
  commit_step(src, 0);
  ObjectId tip = commit_step(src, 1);
  std::vector<std::tuple<objects::ObjectType, ObjectId, std::string>> all;
  ObjectId tree;
  {
    RepoTransaction t(src, false);
    tree = t.store.commit(tip).tree;
    for (const auto& id : objects_to_send(t.store, {tip}, {})) {
      StoredObject o = t.store.read(id);
      all.emplace_back(o.type, id, o.bytes);
    }
  }
  Repository victim = Repository::init(root_ / "victim");
  ObjectId before = commit_step(victim, 5);
  size_t objects_before = stored_objects(victim);
  Advertisement adv;
  adv.refs = {{"refs/heads/main", tip}};
  FetchSpec spec;
  spec.dst_prefix = "refs/remotes/evil/";

  auto expect_rejected = [&](const std::string& pack, const std::string& why) {
    FakeServer server(adv, pack);
    try {
      fetch_over(victim, server.channel(), spec);
      ADD_FAILURE() << "the transfer was accepted; expected: " << why;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    EXPECT_EQ(stored_objects(victim), objects_before);
    EXPECT_EQ(ref(victim, "refs/remotes/evil/main"), std::nullopt);
    EXPECT_EQ(ref(victim, "HEAD"), before);
    expect_sound(victim);
  };

  // An object whose bytes are not those its id names (one byte of the commit changed).
  auto tampered = all;
  for (auto& [type, id, bytes] : tampered)
    if (type == objects::ObjectType::Commit && id == tip) bytes[bytes.size() - 2] ^= 1;
  expect_rejected(raw_pack(tampered), "do not match its id");

  // A commit whose tree is missing.
  auto no_tree = all;
  std::erase_if(no_tree, [&](const auto& o) { return std::get<1>(o) == tree; });
  expect_rejected(raw_pack(no_tree), "neither in the transfer nor here");

  // A truncated stream.
  std::string cut = raw_pack(all);
  expect_rejected(cut.substr(0, cut.size() - 20), "ended early");

  // The honest pack is accepted.
  FakeServer server(adv, raw_pack(all));
  FetchResult r = fetch_over(victim, server.channel(), spec);
  EXPECT_EQ(r.pack.objects, all.size());
  EXPECT_EQ(ref(victim, "refs/remotes/evil/main"), tip);
  expect_sound(victim);
}

TEST_F(Share, MaliciousClientPushIsRejectedWhole) {
  Repository src = Repository::init(root_ / "src");
  commit_step(src, 0);
  ObjectId tip = commit_step(src, 1);
  std::vector<std::tuple<objects::ObjectType, ObjectId, std::string>> objs;
  {
    RepoTransaction t(src, false);
    for (const auto& id : objects_to_send(t.store, {tip}, {})) {
      StoredObject o = t.store.read(id);
      if (o.type == objects::ObjectType::MeshDelta) o.bytes.back() ^= 1;  // a corrupted mesh version
      objs.emplace_back(o.type, id, o.bytes);
    }
  }
  Repository hub = Repository::init_bare(root_ / "hub");
  size_t before = stored_objects(hub);
  std::thread server;
  int fd = serve_in_thread(hub, server);
  {
    FdChannel c(fd, fd);
    read_advertisement(c);
    write_text(c, "push");
    write_text(c, format_update({"refs/heads/main", std::nullopt, tip, false}));
    write_flush(c);
    std::string raw = raw_pack(objs), z(ZSTD_compressBound(raw.size()), '\0');
    z.resize(ZSTD_compress(z.data(), z.size(), raw.data(), raw.size(), 3));
    write_pack_piece(c, z);
    write_flush(c);
    try {
      read_text(c);
      ADD_FAILURE() << "the server accepted a corrupted push";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("remote: transfer rejected"), std::string::npos) << e.what();
    }
  }
  server.join();
  EXPECT_EQ(ref(hub, "refs/heads/main"), std::nullopt);
  EXPECT_EQ(stored_objects(hub), before);
  expect_sound(hub);
}

// Runs `hook` once, before the first write (the client's command after the refs were read).
class HookedChannel : public Channel {
 public:
  HookedChannel(Channel& inner, std::function<void()> hook) : inner_(inner), hook_(std::move(hook)) {}
  size_t read_some(char* buf, size_t n) override { return inner_.read_some(buf, n); }
  void write_all(std::string_view bytes) override {
    if (hook_) std::exchange(hook_, nullptr)();
    inner_.write_all(bytes);
  }
  void close_write() override { inner_.close_write(); }

 private:
  Channel& inner_;
  std::function<void()> hook_;
};

TEST_F(Share, PushToARefThatMovedMeanwhileIsRefused) {
  Repository a = Repository::init(root_ / "a");
  ObjectId c1 = commit_step(a, 0);
  Repository::init_bare(root_ / "hub");
  add_remote(a, "origin", (root_ / "hub").string());
  push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  // Another branch the hub already has, which "someone else" moves main to.
  {
    RepoTransaction t(a, true);
    t.refs.update("refs/heads/other", c1, std::nullopt);
    t.commit();
  }
  switch_to(a, "other", false, false, std::nullopt);
  ObjectId other = commit_step(a, 3);
  push(a, "origin", {{"refs/heads/other", "refs/heads/other", false}}, false, connect_);
  switch_to(a, "main", false, false, std::nullopt);
  ObjectId c2 = commit_step(a, 1);

  Repository hub = Repository::open_at(root_ / "hub");
  std::thread server;
  int fd = serve_in_thread(hub, server);
  {
    FdChannel client(fd, fd);
    HookedChannel hooked(client, [&] {
      RepoTransaction t(hub, true);  // the server is waiting for the command meanwhile
      t.refs.update("refs/heads/main", other, c1);
      t.commit();
    });
    try {
      push_over(a, hooked, {{"refs/heads/main", "refs/heads/main", false}}, false, false);
      ADD_FAILURE() << "the push was applied over a moved ref";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("moved meanwhile"), std::string::npos) << e.what();
    }
  }
  server.join();
  EXPECT_EQ(ref(hub, "refs/heads/main"), other);
  {
    RepoTransaction t(hub, false);
    EXPECT_FALSE(t.store.has(c2)) << "objects of a refused push were stored";
  }
  expect_sound(hub);
}

TEST_F(Share, OneVertexEditOfTheLargestMeshTravelsAsASmallDelta) {
  const fs::path big = test::shared_data() / "meshes/derived_ogre_subdiv1.obj";
  Repository a = Repository::init(root_ / "a");
  fs::copy_file(big, root_ / "a/m.obj");
  add(a, {"m.obj"});
  commit(a, "v1");
  Repository::init_bare(root_ / "hub");
  add_remote(a, "origin", (root_ / "hub").string());
  push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  // Move one vertex by editing its line of the file.
  std::string text = test::read_file(root_ / "a/m.obj");
  size_t v = text.find("\nv ");
  ASSERT_NE(v, std::string::npos);
  size_t sp = text.find(' ', v + 3);
  text.insert(sp, "1");  // one more digit in the vertex's x coordinate
  { std::ofstream(root_ / "a/m.obj", std::ios::binary) << text; }
  ObjectId v2 = commit(a, "v2");
  PushResult r = push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect_);
  EXPECT_EQ(r.pack.objects, 3u);
  EXPECT_LT(r.bytes_out, 8u * 1024) << "pack " << r.pack.wire_bytes;
  Repository hub = Repository::open_at(root_ / "hub");
  EXPECT_EQ(ref(hub, "refs/heads/main"), v2);
  expect_sound(hub);
}

}  // namespace
}  // namespace mvcs::vcs
