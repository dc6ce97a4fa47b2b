#include "vcs/store/MemoryBackend.h"

#include <optional>

namespace mvcs::vcs {
namespace {

class MemoryTransaction : public Transaction {
 public:
  MemoryTransaction(std::shared_ptr<MemoryBackend::State> s, bool write) : s_(std::move(s)), write_(write) {
    if (write_) lock_ = std::unique_lock(s_->writer);
    // A snapshot gives readers the isolation LMDB's MVCC gives them.
    std::lock_guard g(s_->data_mutex);
    for (int t = 0; t < kTableCount; ++t) view_[t] = s_->tables[t];
  }

  std::optional<std::string> get(Table t, std::string_view key) override {
    auto& m = view_[int(t)];
    auto it = m.find(key);
    if (it == m.end()) return std::nullopt;
    return it->second;
  }
  bool contains(Table t, std::string_view key) override { return view_[int(t)].find(key) != view_[int(t)].end(); }
  void put(Table t, std::string_view key, std::string_view value) override {
    check_write();
    view_[int(t)].insert_or_assign(std::string(key), std::string(value));
  }
  void erase(Table t, std::string_view key) override {
    check_write();
    auto it = view_[int(t)].find(key);
    if (it != view_[int(t)].end()) view_[int(t)].erase(it);
  }
  void scan(Table t, std::string_view prefix,
            const std::function<bool(std::string_view, std::string_view)>& visit) override {
    auto& m = view_[int(t)];
    for (auto it = m.lower_bound(prefix); it != m.end(); ++it) {
      if (std::string_view(it->first).substr(0, prefix.size()) != prefix) break;
      if (!visit(it->first, it->second)) break;
    }
  }
  void commit() override {
    if (!write_) return;
    std::lock_guard g(s_->data_mutex);
    for (int t = 0; t < kTableCount; ++t) s_->tables[t] = std::move(view_[t]);
    lock_.unlock();
    write_ = false;
  }

 private:
  void check_write() {
    if (!write_) throw StorageError("memory store: write in a read-only or finished transaction");
  }
  std::shared_ptr<MemoryBackend::State> s_;
  bool write_;
  std::unique_lock<std::mutex> lock_;
  std::map<std::string, std::string, std::less<>> view_[kTableCount];
};

}  // namespace

MemoryBackend::MemoryBackend() : state_(std::make_shared<State>()) {}
MemoryBackend::~MemoryBackend() = default;

std::unique_ptr<Transaction> MemoryBackend::begin(bool write) {
  return std::make_unique<MemoryTransaction>(state_, write);
}

}  // namespace mvcs::vcs
