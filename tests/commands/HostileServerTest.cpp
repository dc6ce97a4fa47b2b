// Red team (issue 14, item 8): a decompression bomb from a hostile server. 32 KiB on the
// wire declared a 1 GiB object; the client took 4-5 GB of memory inflating it and
// accepted up to 16 GiB. Now a pack whose declarations pass the client's cap
// (transfer.maxpackmb, default 8 GiB) is refused before its bytes are inflated, nothing
// is inflated past what the pack declares, and what it declares is about what it costs.
// The server is an "ssh" that replays a stream made here, whatever the client says.
#include <zstd.h>

#include "objects/Commit.h"
#include "objects/ContentHash.h"
#include "objects/Tree.h"
#include "tests/commands/CliHarness.h"
#include "vcs/remote/Channel.h"
#include "vcs/remote/Protocol.h"

namespace mvcs::test {
namespace {
using objects::ObjectId;
using objects::ObjectType;

std::string varint(uint64_t v) {
  std::string s;
  while (v >= 0x80) s.push_back(char(uint8_t(v) | 0x80)), v >>= 7;
  s.push_back(char(v));
  return s;
}

// Writes the server's side of a clone to `file`: the advertisement of `tip` as main, then
// a pack holding `head` (raw pack bytes) followed by `zeros` zero bytes, compressed as one
// zstd stream and cut into frames.
void write_stream(const fs::path& file, const ObjectId& tip, const std::string& head, uint64_t zeros,
                  const std::string& tail) {
  int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  vcs::FdChannel out(-1, fd);
  vcs::Advertisement adv;
  adv.bare = true;
  adv.head = "refs/heads/main";
  adv.refs = {{"refs/heads/main", tip}};
  vcs::write_advertisement(out, adv);
  ZSTD_CCtx* z = ZSTD_createCCtx();
  std::string buf(ZSTD_CStreamOutSize(), '\0'), chunk(1 << 20, '\0');
  auto pump = [&](std::string_view in, ZSTD_EndDirective mode) {
    ZSTD_inBuffer ib{in.data(), in.size(), 0};
    for (;;) {
      ZSTD_outBuffer ob{buf.data(), buf.size(), 0};
      size_t rc = ZSTD_compressStream2(z, &ob, &ib, mode);
      if (ob.pos) vcs::write_pack_piece(out, std::string_view(buf.data(), ob.pos));
      if (mode == ZSTD_e_end ? rc == 0 : ib.pos == ib.size) break;
    }
  };
  pump(head, ZSTD_e_continue);
  for (uint64_t left = zeros; left > 0;) {
    size_t n = size_t(std::min<uint64_t>(left, chunk.size()));
    pump(std::string_view(chunk.data(), n), ZSTD_e_continue);
    left -= n;
  }
  pump(tail, ZSTD_e_end);
  ZSTD_freeCCtx(z);
  vcs::write_flush(out);
}

class HostileServer : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::path ssh = h.root() / "replay-ssh";
    write_whole_file(ssh, "#!/bin/sh\ncat '" + stream().string() + "'\ncat > /dev/null\n");
    fs::permissions(ssh, fs::perms::owner_all);
    opts.env = {{"MVCS_SSH", ssh.string()}};
    opts.timeout_seconds = 60;
  }
  fs::path stream() const { return h.io() / "stream"; }
  CliHarness h;
  CliOptions opts;
};

TEST_F(HostileServer, APackDeclaringMoreThanTheClientsCapIsRefusedBeforeItIsInflated) {
  // One blob declared 1 GiB and made of zeros: 32 KiB on the wire.
  ObjectId fake = objects::hash_object(ObjectType::Blob, "whatever");
  std::string head = "MVCSPACK\x01" + varint(1);
  head += char(ObjectType::Blob);
  head += fake.raw();
  head += varint(uint64_t(1) << 30);
  write_stream(stream(), fake, head, uint64_t(1) << 30, "MVCSEND!");
  EXPECT_LT(fs::file_size(stream()), 100u << 10);
  h.write("../home/.mvcsconfig", "[transfer]\n\tmaxpackmb = 64\n");
  opts.address_space = uint64_t(1) << 30;
  auto started = std::chrono::steady_clock::now();
  CliResult r = h.run({"clone", "server:/ship.mvcs", "victim"}, opts);
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "over the size limit of 67108864 bytes")) << r.describe();
  EXPECT_FALSE(h.exists("victim"));
  EXPECT_LT(took, 5.0);
}

TEST_F(HostileServer, ABombCostsWhatItDeclaresNotAMultiple) {
  // A valid history whose one file is 192 MiB of zeros (a few hundred KiB on the wire),
  // cloned under a 1 GiB address-space limit: inflating it into the pack, storing it
  // and checking it out must fit, as they would not at several times its size.
  constexpr uint64_t kSize = uint64_t(192) << 20;
  ObjectId blob = objects::hash_object(ObjectType::Blob, std::string(kSize, '\0'));
  objects::Tree tree;
  tree.entries.push_back({"zeros.bin", objects::EntryKind::Blob, false, blob, blob});
  std::string tree_bytes = objects::encode_tree(tree);
  ObjectId tree_id = objects::hash_object(ObjectType::Tree, tree_bytes);
  objects::Commit c;
  c.tree = tree_id;
  c.author = c.committer = {"Mallory", "m@example.com", 1700000000, 0};
  c.message = "zeros\n";
  std::string commit_bytes = objects::encode_commit(c);
  ObjectId tip = objects::hash_object(ObjectType::Commit, commit_bytes);
  std::string head = "MVCSPACK\x01" + varint(3);
  for (auto [type, id, bytes] : {std::tuple{ObjectType::Commit, tip, commit_bytes},
                                 std::tuple{ObjectType::Tree, tree_id, tree_bytes}}) {
    head += char(type);
    head += id.raw();
    head += varint(bytes.size());
    head += bytes;
  }
  head += char(ObjectType::Blob);
  head += blob.raw();
  head += varint(kSize);
  write_stream(stream(), tip, head, kSize, "MVCSEND!");
  opts.address_space = uint64_t(1) << 30;
  CliResult r = h.run({"clone", "-q", "server:/ship.mvcs", "b"}, opts);
  ASSERT_EQ(r.exit, 0) << r.describe();
  EXPECT_EQ(fs::file_size(h.path("b/zeros.bin")), kSize);
  EXPECT_EQ(h.run({"fsck", "-q"}, CliOptions{.cwd = "b"}).exit, 0);
}

}  // namespace
}  // namespace mvcs::test
