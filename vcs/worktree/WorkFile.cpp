#include "vcs/worktree/WorkFile.h"

#include <future>

#include "core/MeshFile.h"
#include "objects/ContentHash.h"
#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

bool is_mesh_path(const std::string& repo_path) { return core::format_from_path(repo_path).has_value(); }

namespace {

// An mtllib is resolved against the OBJ's directory; it must stay inside the work tree so
// that no committed file makes a tool reach outside it.
void check_material_libraries(const core::Mesh& m, const std::string& repo_path) {
  fs::path dir = fs::path(repo_path).parent_path();
  for (const std::string& lib : m.material_libraries) {
    fs::path p(lib);
    std::string norm = (dir / p).lexically_normal().generic_string();
    if (p.is_absolute() || norm == ".." || norm.rfind("../", 0) == 0 || norm.rfind(".mvcs", 0) == 0)
      throw Error(ErrorCode::BadInput, repo_path + ": mtllib '" + lib + "' points outside the work tree");
  }
}

// A mesh file is refused at its first bad piece, not after it is all in memory.
std::string read_mesh_bytes(const fs::path& file, core::MeshFormat format, const std::string& repo_path) {
  try {
    return core::read_mesh_file_bytes(file, format, repo_path);
  } catch (const core::ParseError& e) {
    throw Error(ErrorCode::BadInput, e.what());
  } catch (const std::system_error& e) {
    throw Error(ErrorCode::Io, repo_path + ": " + e.code().message());
  }
}

// The bytes and stat data, not yet hashed.
WorkFile read_unhashed(const fs::path& work_tree, const std::string& repo_path) {
  WorkFile f;
  check_no_symlink_parents(work_tree, repo_path);
  fs::path file = work_tree / repo_path;
  if (!stat_file(file, f.stat, f.executable)) throw Error(ErrorCode::Io, repo_path + ": not a regular file");
  auto format = core::format_from_path(repo_path);
  f.bytes = format ? read_mesh_bytes(file, *format, repo_path) : read_file(file);
  f.stat.size = f.bytes.size();
  if (format) f.kind = objects::EntryKind::Mesh;
  return f;
}

}  // namespace

WorkFile read_work_bytes(const fs::path& work_tree, const std::string& repo_path, bool hashed) {
  WorkFile f = read_unhashed(work_tree, repo_path);
  if (hashed) f.file = f.content = file_id(f.bytes);
  return f;
}

void parse_work_mesh(WorkFile& f, const std::string& repo_path) {
  if (f.kind != objects::EntryKind::Mesh || f.mesh) return;
  try {
    f.mesh = core::read_mesh(f.bytes, *core::format_from_path(repo_path), repo_path);
  } catch (const core::ParseError& e) {
    throw Error(ErrorCode::BadInput, e.what());
  }
  check_material_libraries(*f.mesh, repo_path);
}

void parse_work_file(WorkFile& f, const std::string& repo_path, bool with_layout) {
  if (f.kind != objects::EntryKind::Mesh || f.mesh) return;
  parse_work_mesh(f, repo_path);
  if (!with_layout) {
    f.content = objects::mesh_content_id(*f.mesh);
    return;
  }
  // The layout is one more pass over the file; it overlaps the content hash on a
  // second core (both only read the mesh and the bytes).
  std::future<core::layout::FileLayout> layout =
      std::async(std::launch::async, [&f] { return core::extract_layout(f.bytes, *f.mesh); });
  f.content = objects::mesh_content_id(*f.mesh);
  f.layout = layout.get();
}

WorkFile read_work_file(const fs::path& work_tree, const std::string& repo_path, bool with_layout) {
  WorkFile f = read_unhashed(work_tree, repo_path);
  if (f.kind != objects::EntryKind::Mesh) {
    f.file = f.content = file_id(f.bytes);
    return f;
  }
  // The bytes' hash and the parse are independent: one runs on a second core.
  std::future<objects::ObjectId> file = std::async(std::launch::async, [&f] { return file_id(f.bytes); });
  parse_work_file(f, repo_path, with_layout);
  f.file = file.get();
  return f;
}

std::string mesh_file_bytes(const core::Mesh& mesh) { return core::write_mesh(mesh); }

objects::ObjectId file_id(std::string_view bytes) { return objects::hash_object(objects::ObjectType::Blob, bytes); }

objects::ObjectId file_id(std::span<const std::string_view> parts) {
  return objects::hash_object(objects::ObjectType::Blob, parts);
}


}  // namespace mvcs::vcs
