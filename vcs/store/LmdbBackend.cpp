#include "vcs/store/LmdbBackend.h"

#include "vcs/base/DiskSpace.h"

#include <fcntl.h>
#include <lmdb.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <thread>
#include <vector>

namespace mvcs::vcs {
namespace {

[[noreturn]] void fail(const char* what, int rc) {
  bool damaged = rc == MDB_CORRUPTED || rc == MDB_PAGE_NOTFOUND || rc == MDB_INVALID || rc == MDB_VERSION_MISMATCH;
  throw StorageError(std::string("object store: ") + (damaged ? "the store is damaged at the LMDB level: " : "") +
                     what + ": " + mdb_strerror(rc));
}

// All tables live in LMDB's main database, each key prefixed by its table's byte: one
// B-tree packs small stores into far fewer pages than one database per table would.
std::string table_key(Table t, std::string_view key) {
  std::string k(1, char(t));
  k.append(key);
  return k;
}

// Large values are split so that LMDB wastes no partial pages on them: pieces of exactly
// one overflow page's payload, and a remainder in pieces small enough to sit inside leaf
// pages beside other keys. The pieces live under a hidden table byte (0x80 | table), so
// scans of the table never see them; the main key keeps a one-byte header.
constexpr size_t kPagePayload = 4096 - 16;  // an overflow page's bytes after its header
constexpr size_t kInline = 1900;            // fits a leaf node with its key
constexpr char kWhole = 'V', kSplit = 'C';

std::string piece_key(std::string_view main_key, uint32_t i) {
  std::string k(main_key);
  k[0] = char(uint8_t(k[0]) | 0x80);
  for (int s = 24; s >= 0; s -= 8) k.push_back(char(i >> s));
  return k;
}

// The pieces of a value: full pages, then the remainder: in a page of its own when it is
// more than half a page (inline, it would fill most of a leaf page, and a small store's
// tree would grow a level: two leaves and a branch page instead of one leaf), else in
// inline-sized pieces.
std::vector<std::string_view> pieces_of(std::string_view v) {
  std::vector<std::string_view> out;
  while (v.size() >= kPagePayload) {
    out.push_back(v.substr(0, kPagePayload));
    v.remove_prefix(kPagePayload);
  }
  if (v.size() > kPagePayload / 2) {
    out.push_back(v);
    return out;
  }
  while (!v.empty()) {
    out.push_back(v.substr(0, kInline));
    v.remove_prefix(std::min(v.size(), kInline));
  }
  return out;
}

// LMDB asserts on some damage it finds (a zeroed branch page read as a leaf) and then
// aborts the process; raising instead lets every command, fsck first, report it. The
// exception unwinds through LMDB's C frames (built with unwind tables), which hold no
// resources of their own; the transaction is then aborted as on any failure.
void on_lmdb_assert(MDB_env*, const char* what) {
  throw StorageError(std::string("object store: the store is damaged at the LMDB level (") + what + ")");
}

MDB_val val(std::string_view s) { return MDB_val{s.size(), const_cast<char*>(s.data())}; }
std::string_view view(const MDB_val& v) { return {static_cast<const char*>(v.mv_data), v.mv_size}; }

}  // namespace

struct LmdbBackend::Env {
  MDB_env* env = nullptr;
  MDB_dbi dbi = 0;
  std::filesystem::path dir;
  LmdbOptions options;
  int lock_fd = -1;
  bool pad_short_file = false;  // a salvage copy: extend it instead of refusing it

  ~Env() {
    if (env) mdb_env_close(env);
    if (lock_fd >= 0) ::close(lock_fd);
  }

  void open_env() {
    if (int rc = mdb_env_create(&env)) fail("creating the environment", rc);
    mdb_env_set_maxreaders(env, options.max_readers);
    size_t map = options.initial_map;
    std::error_code ec;
    auto size = std::filesystem::file_size(dir / "data.mdb", ec);
    if (!ec && size * 2 > map) map = size * 2;
    mdb_env_set_mapsize(env, map);
    // NOTLS: read transactions are not tied to threads, so one thread may hold a reader
    // while it writes (as a command that reads history before committing does).
    mdb_env_set_assert(env, on_lmdb_assert);
    if (int rc = mdb_env_open(env, dir.c_str(), MDB_NOTLS, 0644)) {
      mdb_env_close(env);
      env = nullptr;
      fail(("opening " + dir.string()).c_str(), rc);
    }
    check_file_size();
    int dead = 0;
    mdb_reader_check(env, &dead);
    MDB_txn* txn = begin_txn(false);
    int rc = mdb_dbi_open(txn, nullptr, 0, &dbi);
    if (rc) {
      mdb_txn_abort(txn);
      fail("opening the database", rc);
    }
    if ((rc = mdb_txn_commit(txn))) fail("opening the database", rc);
  }

  // A file shorter than the pages its meta page counts (truncated, or cut by a full disk)
  // would raise SIGBUS at the first read of a missing page: refuse it before any read.
  void check_file_size() {
    MDB_envinfo info;
    MDB_stat st;
    mdb_env_info(env, &info);
    mdb_env_stat(env, &st);
    std::error_code ec;
    uint64_t size = std::filesystem::file_size(dir / "data.mdb", ec);
    uint64_t needed = (uint64_t(info.me_last_pgno) + 1) * st.ms_psize;
    if (ec || size >= needed) return;
    if (pad_short_file) {
      std::filesystem::resize_file(dir / "data.mdb", needed, ec);
      if (!ec) return;
    }
    mdb_env_close(env);
    env = nullptr;
    throw StorageError("object store: the store is damaged at the LMDB level: " + (dir / "data.mdb").string() +
                       " holds " + std::to_string(size) + " bytes, but its pages run to " + std::to_string(needed) +
                       " (the file was cut short)");
  }

  void grow() {
    MDB_envinfo info;
    mdb_env_info(env, &info);
    if (int rc = mdb_env_set_mapsize(env, info.me_mapsize * 2)) fail("growing the map", rc);
  }

  MDB_txn* begin_txn(bool write) {
    auto deadline = std::chrono::steady_clock::now() + options.reader_wait;
    auto pause = std::chrono::milliseconds(1);
    for (;;) {
      MDB_txn* txn = nullptr;
      int rc = mdb_txn_begin(env, nullptr, write ? 0 : MDB_RDONLY, &txn);
      if (rc == MDB_MAP_RESIZED) {  // another process grew the map
        if ((rc = mdb_env_set_mapsize(env, 0))) fail("adopting the map size", rc);
        continue;
      }
      // Every slot is taken, possibly because a process that sized the table for fewer
      // readers opened the store first: a slot frees when some transaction ends (or its
      // process dies, which reader_check notices), so wait for one.
      if (rc == MDB_READERS_FULL && std::chrono::steady_clock::now() < deadline) {
        int dead = 0;
        mdb_reader_check(env, &dead);
        if (!dead) std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::milliseconds(50));
        continue;
      }
      if (rc == MDB_READERS_FULL)
        throw StorageError("object store: all " + std::to_string(max_readers()) + " reader slots of " +
                           (dir / "lock.mdb").string() + " stayed in use for " +
                           std::to_string(options.reader_wait.count()) + " ms");
      if (rc) fail("beginning a transaction", rc);
      return txn;
    }
  }

  unsigned max_readers() const {
    unsigned n = 0;
    mdb_env_get_maxreaders(env, &n);
    return n;
  }
};

namespace {

// mvcs's own writer lock (DIR/write.lock), held from before LMDB's writer lock until the
// transaction ends. Growing a full map needs LMDB's transaction aborted, which lets its
// lock go; this one is kept across the growth, so no other writer can commit between a
// transaction's reads and its replayed writes. A descriptor of its own per transaction:
// flock() excludes other descriptors, so threads of one process wait for each other too.
class WriterLock {
 public:
  explicit WriterLock(const std::filesystem::path& dir) {
    fd_ = ::open((dir / "write.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw StorageError("object store: cannot open " + (dir / "write.lock").string());
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) {
        ::close(fd_);
        throw StorageError("object store: cannot lock " + (dir / "write.lock").string());
      }
  }
  ~WriterLock() { ::close(fd_); }  // closing the last descriptor releases the lock
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

 private:
  int fd_ = -1;
};

class LmdbTransaction : public Transaction {
 public:
  LmdbTransaction(std::shared_ptr<LmdbBackend::Env> env, bool write)
      : env_(std::move(env)), write_(write),
        lock_(write ? std::make_unique<WriterLock>(env_->dir) : nullptr), txn_(env_->begin_txn(write)) {}
  ~LmdbTransaction() override {
    if (txn_) mdb_txn_abort(txn_);
  }

  std::optional<std::string> get(Table t, std::string_view key) override {
    MDB_val v;
    std::string k = table_key(t, key);
    if (!find(k, v)) return std::nullopt;
    return assemble(k, view(v));
  }

  bool contains(Table t, std::string_view key) override {
    MDB_val v;
    return find(table_key(t, key), v);
  }

  void put(Table t, std::string_view key, std::string_view value) override {
    std::string k = table_key(t, key);
    remove_pieces(k);
    if (value.size() <= kInline) {
      std::string whole(1, kWhole);
      whole.append(value);
      return apply({std::move(k), std::move(whole), false});
    }
    auto pieces = pieces_of(value);
    for (uint32_t i = 0; i < pieces.size(); ++i) apply({piece_key(k, i), std::string(pieces[i]), false});
    std::string head(1, kSplit);
    for (int s = 24; s >= 0; s -= 8) head.push_back(char(uint32_t(pieces.size()) >> s));
    apply({std::move(k), std::move(head), false});
  }

  void erase(Table t, std::string_view key) override {
    std::string k = table_key(t, key);
    remove_pieces(k);
    apply({std::move(k), {}, true});
  }

  void scan(Table t, std::string_view prefix,
            const std::function<bool(std::string_view, std::string_view)>& visit) override {
    MDB_cursor* cur = nullptr;
    if (int rc = mdb_cursor_open(txn_, env_->dbi, &cur)) fail("opening a cursor", rc);
    struct Close {
      MDB_cursor* c;
      ~Close() { mdb_cursor_close(c); }
    } close{cur};
    std::string start = table_key(t, prefix);
    MDB_val k = val(start), v;
    int rc = mdb_cursor_get(cur, &k, &v, MDB_SET_RANGE);
    while (rc == 0) {
      std::string_view key = view(k);
      if (key.substr(0, start.size()) != start) break;
      std::string value = assemble(std::string(key), view(v));
      if (!visit(key.substr(1), value)) break;
      rc = mdb_cursor_get(cur, &k, &v, MDB_NEXT);
    }
    if (rc && rc != MDB_NOTFOUND) fail("scanning", rc);
  }

  void commit() override {
    for (;;) {
      int rc = mdb_txn_commit(txn_);
      txn_ = nullptr;  // LMDB frees the transaction whether or not the commit succeeded
      if (rc == 0) {
        lock_.reset();  // committed: the next writer may go, as LMDB's own lock lets it
        return;
      }
      if (rc != MDB_MAP_FULL || !write_) fail_writing("committing", rc);
      replay();
    }
  }

 private:
  struct Write {
    std::string key, value;
    bool erase;
  };

  // Logs a write (for replay after growing the map) and applies it.
  void apply(Write w) {
    log_.push_back(std::move(w));
    if (!try_apply(log_.back())) replay();
  }

  uint32_t piece_count(std::string_view head) const {
    uint32_t n = 0;
    for (size_t i = 1; i < 5 && i < head.size(); ++i) n = (n << 8) | uint8_t(head[i]);
    return n;
  }

  std::string assemble(const std::string& key, std::string_view stored) {
    if (stored.empty()) throw StorageError("object store: empty value under a key");
    if (stored[0] == kWhole) return std::string(stored.substr(1));
    if (stored[0] != kSplit || stored.size() != 5) throw StorageError("object store: malformed value header");
    std::string out;
    for (uint32_t i = 0, n = piece_count(stored); i < n; ++i) {
      MDB_val v;
      if (!find(piece_key(key, i), v)) throw StorageError("object store: a piece of a value is missing");
      out.append(view(v));
    }
    return out;
  }

  void remove_pieces(const std::string& key) {
    MDB_val v;
    if (!find(key, v) || view(v).empty() || view(v)[0] != kSplit) return;
    for (uint32_t i = 0, n = piece_count(view(v)); i < n; ++i) apply({piece_key(key, i), {}, true});
  }

  bool find(const std::string& k, MDB_val& v) {
    MDB_val mk = val(k);
    int rc = mdb_get(txn_, env_->dbi, &mk, &v);
    if (rc == MDB_NOTFOUND) return false;
    if (rc) fail("reading", rc);
    return true;
  }

  // False when the map is full; any other failure raises.
  bool try_apply(const Write& w) {
    if (!write_) throw StorageError("object store: write in a read-only transaction");
    MDB_val k = val(w.key), v = val(w.value);
    int rc = w.erase ? mdb_del(txn_, env_->dbi, &k, nullptr) : mdb_put(txn_, env_->dbi, &k, &v, 0);
    if (rc == MDB_MAP_FULL) return false;
    if (rc && !(w.erase && rc == MDB_NOTFOUND)) fail_writing(w.erase ? "deleting" : "writing", rc);
    return true;
  }

  // A full disk says so, naming the file system (LMDB reports a short write as EIO).
  [[noreturn]] void fail_writing(const char* what, int rc) {
    std::filesystem::path file = env_->dir / "data.mdb";
    if (rc > 0 && out_of_space(rc, file))
      throw StorageError(std::string("object store: ") + what + ": " + out_of_space_message(file));
    if (rc == MDB_BAD_VALSIZE)
      throw StorageError(std::string("object store: ") + what + ": a key is longer than the store can hold");
    fail(what, rc);
  }

  // A full map cannot grow under a live transaction: drop it, double the map, and redo
  // every write of this transaction in a fresh one. lock_ is held throughout, so the
  // fresh transaction starts from the very state the dropped one read.
  void replay() {
    for (;;) {
      if (txn_) mdb_txn_abort(txn_);
      txn_ = nullptr;
      env_->grow();
      txn_ = env_->begin_txn(true);
      bool done = true;
      for (const Write& w : log_)
        if (!try_apply(w)) {
          done = false;
          break;
        }
      if (done) return;
    }
  }

  std::shared_ptr<LmdbBackend::Env> env_;
  bool write_;
  std::unique_ptr<WriterLock> lock_;  // declared before txn_: taken first, released last
  MDB_txn* txn_;
  std::vector<Write> log_;
};

}  // namespace

namespace {

std::shared_ptr<LmdbBackend::Env> locked_env(const std::filesystem::path& dir, bool create, const LmdbOptions& options) {
  std::error_code ec;
  if (create) std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw StorageError("object store: no directory " + dir.string());
  auto env = std::make_shared<LmdbBackend::Env>();
  env->dir = dir;
  env->options = options;
  env->lock_fd = ::open((dir / "open.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (env->lock_fd < 0 || ::flock(env->lock_fd, LOCK_SH) != 0)
    throw StorageError("object store: cannot lock " + (dir / "open.lock").string());
  return env;
}

}  // namespace

std::unique_ptr<LmdbBackend> LmdbBackend::open(const std::filesystem::path& dir, bool create,
                                               const LmdbOptions& options) {
  auto env = locked_env(dir, create, options);
  env->open_env();
  return std::unique_ptr<LmdbBackend>(new LmdbBackend(std::move(env)));
}

std::unique_ptr<LmdbBackend> LmdbBackend::open_salvage_copy(const std::filesystem::path& source,
                                                            const std::filesystem::path& scratch) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(scratch, ec);
  fs::copy_file(source / "data.mdb", scratch / "data.mdb", fs::copy_options::overwrite_existing, ec);
  if (ec) throw StorageError("object store: copying " + (source / "data.mdb").string() + ": " + ec.message());
  auto env = locked_env(scratch, false, LmdbOptions{});
  env->pad_short_file = true;
  env->open_env();
  return std::unique_ptr<LmdbBackend>(new LmdbBackend(std::move(env)));
}

LmdbBackend::~LmdbBackend() = default;

std::unique_ptr<Transaction> LmdbBackend::begin(bool write) { return std::make_unique<LmdbTransaction>(env_, write); }

unsigned LmdbBackend::max_readers() const { return env_->max_readers(); }

// Copies the database into a fresh environment in key order with MDB_APPEND, which fills
// each page: LMDB's own compacting copy keeps the half-full pages that random keys
// (object ids) leave behind.
int LmdbBackend::rewrite_dense(const std::filesystem::path& target) {
  MDB_env* out = nullptr;
  int rc = mdb_env_create(&out);
  if (rc) return rc;
  std::error_code ec;
  auto size = std::filesystem::file_size(env_->dir / "data.mdb", ec);
  mdb_env_set_mapsize(out, std::max<size_t>(env_->options.initial_map, ec ? 0 : size * 2));
  // No sync per page while copying; the one sync below makes the copy durable before it
  // replaces the original.
  if ((rc = mdb_env_open(out, target.c_str(), MDB_NOTLS | MDB_NOSYNC, 0644))) {
    mdb_env_close(out);
    return rc;
  }
  MDB_txn* src = env_->begin_txn(false);
  MDB_txn* dst = nullptr;
  if ((rc = mdb_txn_begin(out, nullptr, 0, &dst)) == 0) {
    MDB_dbi d = 0;
    MDB_cursor* cur = nullptr;
    if ((rc = mdb_dbi_open(dst, nullptr, 0, &d)) == 0 && (rc = mdb_cursor_open(src, env_->dbi, &cur)) == 0) {
      MDB_val k, v;
      int c = mdb_cursor_get(cur, &k, &v, MDB_FIRST);
      while (c == 0 && rc == 0) {
        rc = mdb_put(dst, d, &k, &v, MDB_APPEND);
        c = mdb_cursor_get(cur, &k, &v, MDB_NEXT);
      }
      mdb_cursor_close(cur);
      if (rc == 0 && c != MDB_NOTFOUND) rc = c;
    }
    if (rc) mdb_txn_abort(dst);
    else rc = mdb_txn_commit(dst);
  }
  mdb_txn_abort(src);
  if (rc == 0) rc = mdb_env_sync(out, 1);
  mdb_env_close(out);
  return rc;
}

bool LmdbBackend::compact() {
  // Only when this is the sole process with the store open: another one would go on
  // writing to the file this replaces.
  if (env_.use_count() > 1 || ::flock(env_->lock_fd, LOCK_EX | LOCK_NB) != 0) return false;
  namespace fs = std::filesystem;
  fs::path tmp = env_->dir / "compact.tmp";
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  int rc = rewrite_dense(tmp);
  if (rc == 0) {
    mdb_env_close(env_->env);
    env_->env = nullptr;
    fs::rename(tmp / "data.mdb", env_->dir / "data.mdb", ec);
    // No other process has the store open (open.lock is exclusive): the reader table
    // holds nothing, and reopening recreates it at this process's size.
    std::error_code lock_ec;
    fs::remove(env_->dir / "lock.mdb", lock_ec);
    env_->open_env();
  }
  fs::remove_all(tmp, ec);
  ::flock(env_->lock_fd, LOCK_SH);
  if (rc) fail("compacting", rc);
  if (ec) throw StorageError("object store: compacting: " + ec.message());
  return true;
}

}  // namespace mvcs::vcs
