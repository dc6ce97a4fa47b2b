#include "vcs/worktree/WorkEntry.h"

#include "vcs/base/Error.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

IndexEntry write_work_entry(Repository& repo, ObjectStore& store, MeshChain& chain, const std::string& path,
                            const FileEntry& f) {
  std::string bytes = f.kind == objects::EntryKind::Mesh ? chain.file_bytes(f.id)
                                                         : store.read(f.id, objects::ObjectType::Blob).bytes;
  std::filesystem::path file = repo.work_tree() / path;
  std::error_code ec;
  if (std::filesystem::is_directory(std::filesystem::symlink_status(file, ec)))
    throw Error(ErrorCode::WouldOverwrite, "'" + path + "' is a directory in the work tree");
  write_file_atomic(file, bytes, f.executable);
  IndexEntry e = entry_without_stat(f);
  e.file = f.kind == objects::EntryKind::Blob ? f.id : file_id(bytes);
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
