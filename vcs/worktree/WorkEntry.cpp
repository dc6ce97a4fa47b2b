#include "vcs/worktree/WorkEntry.h"

#include <future>

#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

IndexEntry write_work_entry(Repository& repo, ObjectStore& store, MeshChain& chain, const std::string& path,
                            const FileEntry& f) {
  std::string bytes;
  try {
    bytes = f.kind == objects::EntryKind::Mesh ? chain.file_bytes(f.id)
                                               : store.read(f.id, objects::ObjectType::Blob).bytes;
  } catch (const objects::CorruptObject& e) {
    throw objects::CorruptObject("'" + path + "': " + e.what());
  }
  std::filesystem::path file = repo.work_tree() / path;
  std::error_code ec;
  if (std::filesystem::is_directory(std::filesystem::symlink_status(file, ec)))
    throw Error(ErrorCode::WouldOverwrite, "'" + path + "' is a directory in the work tree");
  // A mesh's file id (what status compares the work file with) is hashed on a second
  // core while the bytes are written.
  std::future<objects::ObjectId> id;
  if (f.kind == objects::EntryKind::Mesh) id = std::async(std::launch::async, [&bytes] { return file_id(bytes); });
  write_file_atomic(file, bytes, f.executable);
  IndexEntry e = entry_without_stat(f);
  e.file = id.valid() ? id.get() : f.id;
  bool exec = false;
  stat_file(file, e.stat, exec);
  e.staged_ns = now_ns();
  return e;
}

IndexEntry entry_without_stat(const FileEntry& f) {
  IndexEntry e;
  e.kind = f.kind;
  e.executable = f.executable;
  e.id = f.id;
  e.content = f.content;
  return e;
}

}  // namespace mvcs::vcs
