// One work-tree file as mvcs sees it: a mesh (by its extension) or a blob, with the id
// its content has. Meshes are parsed here, so bad input surfaces as Error(BadInput)
// with the parser's "file:line: what" message.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/Mesh.h"
#include "core/layout/FileLayout.h"
#include "objects/ObjectId.h"
#include "objects/Tree.h"
#include "vcs/store/Index.h"

namespace mvcs::vcs {

struct WorkFile {
  objects::EntryKind kind = objects::EntryKind::Blob;
  std::string bytes;                 // the file as read
  std::optional<core::Mesh> mesh;    // for meshes
  // For meshes, once extracted: what gives back `bytes` from `mesh`.
  std::optional<core::layout::FileLayout> layout;
  objects::ObjectId content;         // mesh content id, or blob id
  objects::ObjectId file;            // the blob id of `bytes` (== content for blobs)
  FileStat stat;
  bool executable = false;
};

// Whether mvcs treats `repo_path` as a mesh (by extension: .obj .ply .off .stl).
bool is_mesh_path(const std::string& repo_path);

// Reads and identifies the file. Raises Error(BadInput) for a mesh that does not parse
// or whose mtllib points outside the work tree, Error(Io) if it cannot be read.
// `with_layout` false leaves a mesh's layout for stage_file() to extract, for callers
// that only compare (status).
WorkFile read_work_file(const std::filesystem::path& work_tree, const std::string& repo_path,
                        bool with_layout = true);

// The first half of read_work_file(): the bytes, stat data and file id, not parsed.
// Without `hashed`, `file` and `content` are left zero ids.
WorkFile read_work_bytes(const std::filesystem::path& work_tree, const std::string& repo_path, bool hashed = true);
// Parses a mesh's bytes and checks its material libraries, leaving `content` (still the
// bytes' id) for the caller: for comparisons that need the mesh, not its content id.
// Raises as read_work_file() does. Nothing to do for a blob.
void parse_work_mesh(WorkFile& f, const std::string& repo_path);
// The second half: parses a mesh's bytes (nothing to do for a blob). Uses one extra
// thread while it runs (the layout is extracted beside the content hash).
void parse_work_file(WorkFile& f, const std::string& repo_path, bool with_layout = true);

// The bytes a merge writes for a mesh it built (the canonical writer's).
std::string mesh_file_bytes(const core::Mesh& mesh);

// The blob id of a file's bytes, whole or as consecutive parts.
objects::ObjectId file_id(std::string_view bytes);
objects::ObjectId file_id(std::span<const std::string_view> parts);

}  // namespace mvcs::vcs
