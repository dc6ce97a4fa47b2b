// gc's packs (vcs/store/ObjectPack.h), on both stores: every packed object reads back as
// it went in, through ObjectPack and through ObjectStore beside loose ones; a new
// generation replaces the old only when it is finished; damage is reported, never read.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include <zstd.h>

#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "tests/vcs/StoreTest.h"
#include "vcs/store/MemoryBackend.h"
#include "vcs/store/ObjectPack.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/store/XzStream.h"

namespace mvcs::vcs {
namespace {
using objects::ObjectId;
using objects::ObjectType;

class ObjectPackTest : public StoreTest {
 protected:
  // Text-like objects that share words, as commits and trees do, of 1-3 KB each: 400 of
  // them fill several blocks.
  static std::vector<std::pair<ObjectId, StoredObject>> objects(int n, int seed) {
    std::mt19937 rng(seed);
    std::vector<std::pair<ObjectId, StoredObject>> out;
    for (int i = 0; i < n; ++i) {
      std::string bytes = "object " + std::to_string(i) + " of seed " + std::to_string(seed) + "\n";
      const size_t size = 1000 + rng() % 2000;
      while (bytes.size() < size) bytes += "v " + std::to_string(rng() % 1000) + " " + std::to_string(rng() % 7) + "\n";
      ObjectType type = i % 3 == 0 ? ObjectType::Commit : i % 3 == 1 ? ObjectType::Tree : ObjectType::Blob;
      out.emplace_back(objects::hash_object(type, bytes), StoredObject{type, bytes});
    }
    return out;
  }

  static void write(Transaction& txn, const std::vector<std::pair<ObjectId, StoredObject>>& objs) {
    PackWriter w(txn);
    for (const auto& [id, o] : objs) w.add(id, o.type, o.bytes);
    EXPECT_EQ(w.finish(), objs.size());
  }
};

TEST_P(ObjectPackTest, EveryPackedObjectReadsBackAndMissingOnesAreMissing) {
  const auto objs = objects(400, 1);
  {
    auto txn = repo_->begin(true);
    write(*txn, objs);
    txn->commit();
  }
  auto txn = repo_->begin(false);
  ObjectPack pack(*txn);
  ASSERT_EQ(pack.size(), objs.size());
  EXPECT_TRUE(pack.check().empty()) << pack.check().front();
  size_t stored = 0;
  for (const auto& [id, o] : objs) {
    ASSERT_TRUE(pack.contains(id));
    auto got = pack.get(id);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->type, o.type);
    EXPECT_EQ(got->bytes, o.bytes);
    EXPECT_EQ(pack.type_of(id), o.type);
    EXPECT_GT(pack.stored_size(id), 0u);
    stored += pack.stored_size(id);
  }
  EXPECT_LE(stored, pack.stored_bytes());
  size_t one_by_one = 0;
  for (const auto& [id, o] : objs) {
    std::string frame(ZSTD_compressBound(o.bytes.size()), '\0');
    one_by_one += ZSTD_compress(frame.data(), frame.size(), o.bytes.data(), o.bytes.size(), 3);
  }
  EXPECT_LT(pack.stored_bytes(), one_by_one) << "the blocks compress what their objects share";
  const ObjectId absent = objects::hash_object(ObjectType::Blob, "not packed");
  EXPECT_FALSE(pack.contains(absent));
  EXPECT_FALSE(pack.get(absent));

  // In pack order, each block once.
  size_t i = 0;
  pack.for_each([&](const ObjectId& id, const StoredObject& o) {
    EXPECT_EQ(id, objs[i].first);
    EXPECT_EQ(o.bytes, objs[i].second.bytes);
    ++i;
    return true;
  });
  EXPECT_EQ(i, objs.size());

  // Prefixes of every length up to past the index's 8 bytes.
  for (size_t len : {0u, 1u, 2u, 7u, 8u, 9u, 32u}) {
    const std::string prefix(objs[5].first.raw().substr(0, len));
    std::vector<ObjectId> expected;
    for (const auto& [id, o] : objs)
      if (id.raw().substr(0, len) == prefix) expected.push_back(id);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(pack.ids_with_prefix(prefix), expected) << len;
  }
}

TEST_P(ObjectPackTest, TheStoreReadsLooseAndPackedAlike) {
  const auto objs = objects(60, 2);
  auto txn = repo_->begin(true);
  write(*txn, objs);
  ObjectStore store(*txn);
  const ObjectId loose = store.put(ObjectType::Blob, "a loose blob");
  EXPECT_EQ(store.count(), objs.size() + 1);
  for (const auto& [id, o] : objs) {
    ASSERT_TRUE(store.has(id));
    EXPECT_EQ(store.read(id).bytes, o.bytes);
    EXPECT_EQ(store.type_of(id), o.type);
    size_t whole = 0;
    EXPECT_EQ(store.read_prefix(id, 10, &whole), o.bytes.substr(0, 10));
    EXPECT_EQ(whole, o.bytes.size());
  }
  // put() of a packed object writes nothing.
  const size_t loose_before = [&] {
    size_t n = 0;
    txn->scan(Table::Objects, "", [&](std::string_view, std::string_view) { return ++n, true; });
    return n;
  }();
  EXPECT_EQ(store.put(objs[0].second.type, objs[0].second.bytes), objs[0].first);
  EXPECT_EQ(loose_before, 1u);
  size_t loose_after = 0;
  txn->scan(Table::Objects, "", [&](std::string_view, std::string_view) { return ++loose_after, true; });
  EXPECT_EQ(loose_after, 1u);

  std::vector<ObjectId> all;
  store.for_each_id("", [&](const ObjectId& id) { return all.push_back(id), true; });
  EXPECT_EQ(all.size(), objs.size() + 1);
  EXPECT_TRUE(std::is_sorted(all.begin(), all.end()));
  EXPECT_TRUE(std::binary_search(all.begin(), all.end(), loose));
}

TEST_P(ObjectPackTest, ANewGenerationReplacesTheOldOnlyWhenFinished) {
  const auto first = objects(300, 3), second = objects(50, 4);
  auto txn = repo_->begin(true);
  write(*txn, first);
  ObjectPack old(*txn);
  PackWriter w(*txn);
  for (size_t i = 0; i < first.size(); i += 10) {
    // Read from the old generation while the new one is written, as gc does.
    auto o = old.get(first[i].first);
    ASSERT_TRUE(o);
    w.add(first[i].first, o->type, o->bytes);
  }
  for (const auto& [id, o] : second) w.add(id, o.type, o.bytes);
  EXPECT_EQ(ObjectPack(*txn).size(), first.size()) << "unfinished, the old pack is in force";
  w.finish();
  ObjectPack now(*txn);
  EXPECT_EQ(now.generation(), old.generation() + 1);
  EXPECT_EQ(now.size(), 30u + second.size());
  EXPECT_TRUE(now.check().empty());
  EXPECT_TRUE(now.contains(first[10].first));
  EXPECT_FALSE(now.contains(first[11].first));
  for (const auto& [id, o] : second) EXPECT_EQ(now.get(id)->bytes, o.bytes);
  size_t blocks = 0;
  txn->scan(Table::Packs, "b", [&](std::string_view, std::string_view) { return ++blocks, true; });
  EXPECT_LE(blocks, 2u) << "the old generation's blocks are gone";

  // An empty pack leaves nothing behind.
  PackWriter(*txn).finish();
  size_t left = 0;
  txn->scan(Table::Packs, "", [&](std::string_view, std::string_view) { return ++left, true; });
  EXPECT_EQ(left, 0u);
  EXPECT_EQ(ObjectPack(*txn).size(), 0u);
}

TEST_P(ObjectPackTest, DamageIsReportedNeverRead) {
  const auto objs = objects(200, 5);
  auto txn = repo_->begin(true);
  write(*txn, objs);
  std::string key;
  std::string value;
  txn->scan(Table::Packs, "b", [&](std::string_view k, std::string_view v) {
    key = k, value = v;
    return false;
  });
  ASSERT_FALSE(key.empty());

  // A block that does not inflate (its CRC32 fails where the bytes still would).
  std::string broken = value;
  broken[broken.size() / 2] ^= 0x5a;
  txn->put(Table::Packs, key, broken);
  {
    ObjectPack pack(*txn);
    EXPECT_THROW(pack.get(objs[0].first), objects::CorruptObject);
    ASSERT_FALSE(pack.check().empty());
    EXPECT_NE(pack.check().front().find("pack block 0"), std::string::npos) << pack.check().front();
  }
  // A block gone.
  txn->erase(Table::Packs, key);
  EXPECT_THROW(ObjectPack(*txn).get(objs[0].first), objects::CorruptObject);
  txn->put(Table::Packs, key, value);
  EXPECT_EQ(ObjectPack(*txn).get(objs[0].first)->bytes, objs[0].second.bytes);

  // An index that does not parse, or whose entry names another object.
  std::string index = *txn->get(Table::Packs, "i");
  txn->put(Table::Packs, "i", index.substr(0, index.size() - 3));
  EXPECT_THROW(ObjectPack pack(*txn), objects::CorruptObject);
  // u8 format, varint generation, varint block count, a one-byte count per block (fewer
  // than 128 objects each), then the entries: the first one's prefix ends at byte 7.
  ASSERT_LT(uint8_t(index[2]), 128);
  std::string swapped = index;
  swapped[3 + uint8_t(index[2]) + 7] ^= 0x01;  // still in order: the next prefix differs earlier
  txn->put(Table::Packs, "i", swapped);
  ObjectPack pack(*txn);
  auto problems = pack.check();
  ASSERT_FALSE(problems.empty()) << "a damaged index entry";
  EXPECT_NE(problems.front().find("pack index"), std::string::npos) << problems.front();
}

std::string unhex(std::string_view h) {
  std::string out;
  for (size_t i = 0; i + 1 < h.size(); i += 2) out.push_back(char(std::stoi(std::string(h.substr(i, 2)), nullptr, 16)));
  return out;
}

// docs/format.md, "Packs": the index and the block's inflated bytes, computed from the
// spec with Python's hashlib (ids) and by hand (varints).
TEST(PackFormat, IndexAndBlockBytesAreFrozen) {
  MemoryBackend backend;
  auto txn = backend.begin(true);
  const ObjectId a = objects::hash_object(ObjectType::Blob, "hello"), b = objects::hash_object(ObjectType::Blob, "world"),
                 c = objects::hash_object(ObjectType::Commit, "x");
  PackWriter w(*txn);
  w.add(a, ObjectType::Blob, "hello");
  w.add(b, ObjectType::Blob, "world");
  w.add(c, ObjectType::Commit, "x");
  EXPECT_EQ(w.finish(), 3u);
  EXPECT_EQ(*txn->get(Table::Packs, "i"),
            unhex("01010103126390d95696a34c009bc6c2f755540bea01f83f1e0e040cfb2f02"));
  auto block = txn->get(Table::Packs, std::string("b") + std::string(7, '\0') + '\x01' + std::string(4, '\0'));
  ASSERT_TRUE(block);
  // u8 1, varint 113 (the inflated size), then an xz stream (its magic bytes first).
  EXPECT_EQ(block->substr(0, 2), "\x01\x71");
  EXPECT_EQ(block->substr(2, 6), std::string("\xfd" "7zXZ\0", 6));
  EXPECT_EQ(inflate_xz_stream(std::string_view(*block).substr(2), 113, "block"),
            unhex("126390d95696a34c5198cace31e370cb9fd14442e4607f17ed2e257f8480b7c7010568656c6c6f"
                  "9bc6c2f755540bea331c5a1d2964cb1f290f1685b0a94bff068a321e585b9c0f0105776f726c64"
                  "f83f1e0e040cfb2fc8e18222bc3fd0a5c8d66247322342ae3a75e68bfe5373f0050178"));
  size_t keys = 0;
  txn->scan(Table::Packs, "", [&](std::string_view, std::string_view) { return ++keys, true; });
  EXPECT_EQ(keys, 2u);
}

INSTANTIATE_TEST_SUITE_P(Stores, ObjectPackTest, ::testing::Bool());

}  // namespace
}  // namespace mvcs::vcs
