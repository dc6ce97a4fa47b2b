// One work-tree file as mvcs sees it: a mesh (by its extension) or a blob, with the id
// its content has. Meshes are parsed here, so bad input surfaces as Error(BadInput)
// with the parser's "file:line: what" message.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/Mesh.h"
#include "objects/ObjectId.h"
#include "objects/Tree.h"
#include "vcs/store/Index.h"

namespace mvcs::vcs {

struct WorkFile {
  objects::EntryKind kind = objects::EntryKind::Blob;
  std::string bytes;                 // the file as read
  std::optional<core::Mesh> mesh;    // for meshes
  objects::ObjectId content;         // mesh content id, or blob id
  FileStat stat;
  bool executable = false;
};

// Whether mvcs treats `repo_path` as a mesh (by extension: .obj .ply .off .stl).
bool is_mesh_path(const std::string& repo_path);

// Reads and identifies the file. Raises Error(BadInput) for a mesh that does not parse
// or whose mtllib points outside the work tree, Error(Io) if it cannot be read.
WorkFile read_work_file(const std::filesystem::path& work_tree, const std::string& repo_path);

// The bytes a checkout writes for a mesh.
std::string mesh_file_bytes(const core::Mesh& mesh);

}  // namespace mvcs::vcs
