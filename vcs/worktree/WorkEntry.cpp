#include "vcs/worktree/WorkEntry.h"

#include <string>
#include <string_view>
#include <vector>

#include "objects/CorruptObject.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/base/Error.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

IndexEntry write_work_entry(Repository& repo, ObjectStore& store, MeshChain& chain, const std::string& path,
                            const FileEntry& f) {
  std::filesystem::path file = repo.work_tree() / path;
  std::error_code ec;
  if (std::filesystem::is_directory(std::filesystem::symlink_status(file, ec)))
    throw Error(ErrorCode::WouldOverwrite, "'" + path + "' is a directory in the work tree");
  IndexEntry e = entry_without_stat(f);
  if (f.kind == objects::EntryKind::Mesh) {
    // A large mesh is written while the rest of it is formatted, and its file id (what
    // status compares the work file with) is hashed while the last pieces are written
    // and fsynced.
    AtomicFileWriter out(file, f.executable);
    try {
      chain.write_file(f.id, [&out](std::string_view piece) { out.append(std::string(piece)); });
    } catch (const objects::CorruptObject& err) {
      throw objects::CorruptObject("'" + path + "': " + err.what());
    }
    out.close();
    const std::vector<std::string_view> parts(out.pieces().begin(), out.pieces().end());
    e.file = file_id(parts);
    out.commit();
  } else {
    std::string bytes;
    try {
      bytes = store.read(f.id, objects::ObjectType::Blob).bytes;
    } catch (const objects::CorruptObject& err) {
      throw objects::CorruptObject("'" + path + "': " + err.what());
    }
    write_file_atomic(file, bytes, f.executable);
    e.file = f.id;
  }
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
