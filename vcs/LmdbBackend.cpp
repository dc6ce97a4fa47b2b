#include "vcs/LmdbBackend.h"

#include <fcntl.h>
#include <lmdb.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <vector>

namespace mvcs::vcs {
namespace {

constexpr const char* kTableNames[kTableCount] = {"objects", "refs", "index", "keyframes", "state"};

[[noreturn]] void fail(const char* what, int rc) {
  throw StorageError(std::string("object store: ") + what + ": " + mdb_strerror(rc));
}

MDB_val val(std::string_view s) { return MDB_val{s.size(), const_cast<char*>(s.data())}; }
std::string_view view(const MDB_val& v) { return {static_cast<const char*>(v.mv_data), v.mv_size}; }

}  // namespace

struct LmdbBackend::Env {
  MDB_env* env = nullptr;
  std::array<MDB_dbi, kTableCount> dbi{};
  std::filesystem::path dir;
  size_t initial_map = 0;
  int lock_fd = -1;
  ~Env() {
    if (env) mdb_env_close(env);
    if (lock_fd >= 0) ::close(lock_fd);
  }
  void open_env();
  void grow() {
    MDB_envinfo info;
    mdb_env_info(env, &info);
    if (int rc = mdb_env_set_mapsize(env, info.me_mapsize * 2)) fail("growing the map", rc);
  }
  MDB_txn* begin_txn(bool write) {
    for (;;) {
      MDB_txn* txn = nullptr;
      int rc = mdb_txn_begin(env, nullptr, write ? 0 : MDB_RDONLY, &txn);
      if (rc == MDB_MAP_RESIZED) {  // another process grew the map
        if ((rc = mdb_env_set_mapsize(env, 0))) fail("adopting the map size", rc);
        continue;
      }
      if (rc) fail("beginning a transaction", rc);
      return txn;
    }
  }
};

namespace {

class LmdbTransaction : public Transaction {
 public:
  LmdbTransaction(std::shared_ptr<LmdbBackend::Env> env, bool write)
      : env_(std::move(env)), write_(write), txn_(env_->begin_txn(write)) {}
  ~LmdbTransaction() override {
    if (txn_) mdb_txn_abort(txn_);
  }

  std::optional<std::string> get(Table t, std::string_view key) override {
    MDB_val k = val(key), v;
    int rc = mdb_get(txn_, env_->dbi[int(t)], &k, &v);
    if (rc == MDB_NOTFOUND) return std::nullopt;
    if (rc) fail("reading", rc);
    return std::string(view(v));
  }

  bool contains(Table t, std::string_view key) override {
    MDB_val k = val(key), v;
    int rc = mdb_get(txn_, env_->dbi[int(t)], &k, &v);
    if (rc == MDB_NOTFOUND) return false;
    if (rc) fail("reading", rc);
    return true;
  }

  void put(Table t, std::string_view key, std::string_view value) override {
    log_.push_back({t, std::string(key), std::string(value), false});
    if (!try_apply(log_.back())) replay();
  }

  void erase(Table t, std::string_view key) override {
    log_.push_back({t, std::string(key), {}, true});
    if (!try_apply(log_.back())) replay();
  }

  void scan(Table t, std::string_view prefix,
            const std::function<bool(std::string_view, std::string_view)>& visit) override {
    MDB_cursor* cur = nullptr;
    if (int rc = mdb_cursor_open(txn_, env_->dbi[int(t)], &cur)) fail("opening a cursor", rc);
    struct Close { MDB_cursor* c; ~Close() { mdb_cursor_close(c); } } close{cur};
    MDB_val k = val(prefix), v;
    int rc = prefix.empty() ? mdb_cursor_get(cur, &k, &v, MDB_FIRST)
                            : mdb_cursor_get(cur, &k, &v, MDB_SET_RANGE);
    while (rc == 0) {
      std::string_view key = view(k);
      if (key.substr(0, prefix.size()) != prefix) break;
      if (!visit(key, view(v))) break;
      rc = mdb_cursor_get(cur, &k, &v, MDB_NEXT);
    }
    if (rc && rc != MDB_NOTFOUND) fail("scanning", rc);
  }

  void commit() override {
    for (;;) {
      int rc = mdb_txn_commit(txn_);
      txn_ = nullptr;  // LMDB frees the transaction whether or not the commit succeeded
      if (rc == 0) return;
      if (rc != MDB_MAP_FULL || !write_) fail("committing", rc);
      replay();
    }
  }

 private:
  struct Write {
    Table table;
    std::string key, value;
    bool erase;
  };

  // False when the map is full; any other failure raises.
  bool try_apply(const Write& w) {
    if (!write_) throw StorageError("object store: write in a read-only transaction");
    MDB_val k = val(w.key), v = val(w.value);
    int rc = w.erase ? mdb_del(txn_, env_->dbi[int(w.table)], &k, nullptr)
                     : mdb_put(txn_, env_->dbi[int(w.table)], &k, &v, 0);
    if (rc == MDB_MAP_FULL) return false;
    if (rc && !(w.erase && rc == MDB_NOTFOUND)) fail(w.erase ? "deleting" : "writing", rc);
    return true;
  }

  // A full map cannot grow under a live transaction: drop it, double the map, and redo
  // every write of this transaction in a fresh one.
  void replay() {
    for (;;) {
      if (txn_) mdb_txn_abort(txn_);
      txn_ = nullptr;
      env_->grow();
      txn_ = env_->begin_txn(true);
      bool done = true;
      for (const Write& w : log_)
        if (!try_apply(w)) { done = false; break; }
      if (done) return;
    }
  }

  std::shared_ptr<LmdbBackend::Env> env_;
  bool write_;
  MDB_txn* txn_;
  std::vector<Write> log_;
};

}  // namespace

void LmdbBackend::Env::open_env() {
  if (int rc = mdb_env_create(&env)) fail("creating the environment", rc);
  mdb_env_set_maxdbs(env, kTableCount + 2);
  size_t map = initial_map;
  std::error_code size_ec;
  auto size = std::filesystem::file_size(dir / "data.mdb", size_ec);
  if (!size_ec && size * 2 > map) map = size * 2;
  mdb_env_set_mapsize(env, map);
  // NOTLS: read transactions are not tied to threads, so one thread may hold a reader
  // while it writes (as a command that reads history before committing does).
  if (int rc = mdb_env_open(env, dir.c_str(), MDB_NOTLS, 0644)) {
    mdb_env_close(env);
    env = nullptr;
    fail(("opening " + dir.string()).c_str(), rc);
  }
  int dead = 0;
  mdb_reader_check(env, &dead);
  // Readers open the tables in a read transaction so they never wait for a writer; only
  // a new store needs a write transaction to create them.
  for (bool write : {false, true}) {
    MDB_txn* txn = begin_txn(write);
    int rc = 0;
    for (int t = 0; t < kTableCount && rc == 0; ++t)
      rc = mdb_dbi_open(txn, kTableNames[t], write ? MDB_CREATE : 0, &dbi[t]);
    if (rc == MDB_NOTFOUND && !write) {
      mdb_txn_abort(txn);
      continue;
    }
    if (rc) {
      mdb_txn_abort(txn);
      fail("opening a table", rc);
    }
    if ((rc = mdb_txn_commit(txn))) fail("opening tables", rc);
    break;
  }
}

std::unique_ptr<LmdbBackend> LmdbBackend::open(const std::filesystem::path& dir, bool create, size_t initial_map) {
  std::error_code ec;
  if (create) std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw StorageError("object store: no directory " + dir.string());
  auto env = std::make_shared<Env>();
  env->dir = dir;
  env->initial_map = initial_map;
  env->lock_fd = ::open((dir / "open.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (env->lock_fd < 0 || ::flock(env->lock_fd, LOCK_SH) != 0)
    throw StorageError("object store: cannot lock " + (dir / "open.lock").string());
  env->open_env();
  return std::unique_ptr<LmdbBackend>(new LmdbBackend(std::move(env)));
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
  int rc = mdb_env_copy2(env_->env, tmp.c_str(), MDB_CP_COMPACT);
  if (rc == 0) {
    mdb_env_close(env_->env);
    env_->env = nullptr;
    fs::rename(tmp / "data.mdb", env_->dir / "data.mdb", ec);
    env_->open_env();
  }
  fs::remove_all(tmp, ec);
  ::flock(env_->lock_fd, LOCK_SH);
  if (rc) fail("compacting", rc);
  if (ec) throw StorageError("object store: compacting: " + ec.message());
  return true;
}

LmdbBackend::~LmdbBackend() = default;

std::unique_ptr<Transaction> LmdbBackend::begin(bool write) {
  return std::make_unique<LmdbTransaction>(env_, write);
}

}  // namespace mvcs::vcs
