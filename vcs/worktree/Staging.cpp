#include "vcs/worktree/Staging.h"

#include <future>

#include "core/MeshFile.h"
#include "vcs/base/Error.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
using objects::EntryKind;

namespace {
// A change made right after staging can keep the file's size and, within the timestamp's
// granularity, its mtime. File systems that keep whole seconds (or 2 s, FAT) need a wide
// window; nanosecond ones lag the clock the entry's time comes from only by the kernel's
// coarse tick (a few ms), so a file staged more than this after its last change is
// trusted by its stat data.
constexpr int64_t kCoarseWindowNs = 2'000'000'000;
constexpr int64_t kFineWindowNs = 50'000'000;
}  // namespace

bool racy(const IndexEntry& e) {
  const bool whole_seconds = e.stat.mtime_ns % 1'000'000'000 == 0;
  return e.stat.mtime_ns + (whole_seconds ? kCoarseWindowNs : kFineWindowNs) >= e.staged_ns;
}

WorkState compare_work_file(const std::filesystem::path& work_tree, const std::string& path,
                            const IndexEntry& entry, std::optional<WorkFile>* loaded, bool with_layout,
                            const std::function<void()>& while_parsing) {
  FileStat st;
  bool exec = false;
  if (!stat_file(work_tree / path, st, exec)) return WorkState::Deleted;
  if (st == entry.stat && exec == entry.executable && !racy(entry)) return WorkState::Unchanged;
  if (entry.kind == EntryKind::Blob && st.size != entry.stat.size && entry.stat.size != 0)
    return WorkState::Modified;
  WorkFile f;
  try {
    f = read_work_bytes(work_tree, path);
    // Format 2 entries know the file's bytes: a racy file is re-hashed, never re-parsed.
    if (entry.file) {
      if (f.file == *entry.file && f.kind == entry.kind && f.executable == entry.executable) return WorkState::Unchanged;
      if (loaded) {
        if (while_parsing && f.kind == EntryKind::Mesh) {
          std::future<void> parsed = std::async(std::launch::async, [&] { parse_work_file(f, path, with_layout); });
          try {
            while_parsing();
          } catch (...) {
            parsed.wait();
            throw;
          }
          parsed.get();
        } else {
          parse_work_file(f, path, with_layout);
        }
        *loaded = std::move(f);
      }
      return WorkState::Modified;
    }
    parse_work_file(f, path, with_layout);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::BadInput) return WorkState::Modified;
    throw;
  }
  // Format 1 entries knew only the mesh: the same mesh is taken as the same file, as then.
  bool same = f.kind == entry.kind && f.content == entry.content && f.executable == entry.executable;
  if (loaded) *loaded = std::move(f);
  return same ? WorkState::Unchanged : WorkState::Modified;
}

WorkState compare_work_bytes(const std::filesystem::path& work_tree, const std::string& path,
                             const IndexEntry& entry, std::optional<WorkFile>* read) {
  FileStat st;
  bool exec = false;
  if (!stat_file(work_tree / path, st, exec)) return WorkState::Deleted;
  if (st == entry.stat && exec == entry.executable && !racy(entry)) return WorkState::Unchanged;
  // Another size is other bytes: read, not hashed (a status of an edit has no use for it).
  const bool resized = st.size != entry.stat.size && entry.stat.size != 0;
  *read = read_work_bytes(work_tree, path, !resized);
  if (resized) return WorkState::Modified;
  const WorkFile& f = **read;
  const bool same = entry.file && f.file == *entry.file && f.kind == entry.kind && f.executable == entry.executable;
  return same ? WorkState::Unchanged : WorkState::Modified;
}

std::function<void()> rebuild_base(MeshChain& chain, const FlatTree& head, const std::string& path) {
  auto h = head.find(path);
  if (h == head.end() || h->second.kind != EntryKind::Mesh) return {};
  const objects::ObjectId base = h->second.id;
  return [&chain, base] { chain.load(base); };
}

IndexEntry stage_file(ObjectStore& store, MeshChain& chain, const WorkFile& file,
                      const std::optional<FileEntry>& head, const std::optional<IndexEntry>& current) {
  IndexEntry e;
  e.kind = file.kind;
  e.executable = file.executable;
  e.content = file.content;
  e.file = file.file;
  e.stat = file.stat;
  e.staged_ns = now_ns();
  // A file read for comparing only (status) has its layout extracted here.
  std::optional<core::layout::FileLayout> extracted;
  auto layout = [&]() -> const core::layout::FileLayout& {
    if (file.layout) return *file.layout;
    if (!extracted) extracted = core::extract_layout(file.bytes, *file.mesh);
    return *extracted;
  };
  // A stored version is reused only for the very same bytes: the same mesh with another
  // layout (a re-export, other line endings) is a new version of the file.
  auto same = [&](EntryKind kind, const objects::ObjectId& id, const objects::ObjectId& content) {
    if (kind != file.kind || content != file.content) return false;
    return kind == EntryKind::Blob || chain.layout(id) == layout();
  };
  if (current && current->file ? *current->file == file.file && current->kind == file.kind
                               : current && same(current->kind, current->id, current->content)) {
    e.id = current->id;
  } else if (head && same(head->kind, head->id, head->content)) {
    e.id = head->id;
  } else if (file.kind == EntryKind::Blob) {
    e.id = store.put(objects::ObjectType::Blob, file.bytes);
  } else {
    std::optional<objects::ObjectId> base;
    if (head && head->kind == EntryKind::Mesh) base = head->id;
    e.id = chain.store(*file.mesh, file.content, base, layout()).delta;
  }
  return e;
}

}  // namespace mvcs::vcs
