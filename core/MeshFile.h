// Reading and writing mesh files: OBJ, PLY (ASCII, binary LE/BE), OFF, STL (ASCII, binary).
//
// Contract
// - read_mesh() parses bytes that are entirely in memory and returns the exact arrays
//   (see core/Mesh.h). It throws ParseError("name:line: what") on anything malformed:
//   bad or out-of-range indices, truncation, counts that the bytes cannot hold (checked
//   before allocating), unsupported statements. It never repairs or drops data.
// - write_mesh() returns file bytes in mesh.format/mesh.encoding such that
//   read_mesh(write_mesh(m)) == m for every m that read_mesh() returned (and any edit
//   of it that keeps the invariants in core/Mesh.h). Numbers are written in shortest
//   round-trip form. It throws std::invalid_argument, rather than drop anything, for a
//   mesh its format cannot store (e.g. texcoords in a PLY, quads in a binary STL).
// - What each format reads and writes exactly: core/ObjFormat.h, core/PlyFormat.h,
//   core/OffFormat.h, core/StlFormat.h.
// - Text formats accept LF and CRLF alike (identical results) and skip a UTF-8 BOM; a
//   NUL byte in text is an error. Line numbers in errors are 1-based; binary errors
//   have line 0 and a byte offset in the message.
// - NaN and Inf coordinates are data, not errors: they are kept bit for bit
//   (docs/format.md, "Non-finite coordinates").
// - Pure functions: no file system (but for the two readers at the end), no globals;
//   thread-safe.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/ByteSink.h"
#include "core/Mesh.h"
#include "core/ParseError.h"
#include "core/layout/FileLayout.h"

namespace mvcs::core {

struct ReadOptions {
  // Upper bound on vertices, faces or corners that a header may declare; larger counts
  // are refused before anything is allocated.
  size_t max_elements = size_t(1) << 30;
};

// The format a path's extension names (case-insensitive .obj .ply .off .stl), if any.
std::optional<MeshFormat> format_from_path(std::string_view path);

// The format the bytes look like (PLY/OFF magic, STL size or "solid", OBJ statements),
// for callers with no useful file name, such as git's temporary files. Only the start of
// the bytes is inspected; nullopt when nothing matches (also for comments only).
std::optional<MeshFormat> sniff_format(std::string_view bytes);

Mesh read_mesh(std::string_view bytes, MeshFormat format, const std::string& name,
               const ReadOptions& options = {});

std::string write_mesh(const Mesh& mesh);

// The layout of `bytes` (core/layout/FileLayout.h), which read_mesh() parsed into `mesh`:
// write_mesh(mesh, extract_layout(bytes, mesh), LayoutFit::Own) == bytes always holds,
// because the layout is verified by writing it so before it is returned. A file the format's regular
// forms cannot express gets a verbatim layout (the bytes themselves); one the canonical
// writer reproduces gets the empty layout.
layout::FileLayout extract_layout(std::string_view bytes, const Mesh& mesh);

// `mesh` written as `layout` says (core/layout/FileLayout.h: LayoutFit says whether the
// layout is the mesh's own); the empty layout is write_mesh(mesh). A verbatim layout
// gives back its bytes, whatever the mesh. Throws as write_mesh(mesh) does.
std::string write_mesh(const Mesh& mesh, const layout::FileLayout& layout,
                       layout::LayoutFit fit = layout::LayoutFit::Adapted);

// The same bytes, handed to `sink` as they are made (core/ByteSink.h), in pieces of
// about 2 MiB for a layout's records; a verbatim layout and the canonical writer's
// output in one piece. So a caller can write a large file while the rest is formatted.
void write_mesh(const Mesh& mesh, const layout::FileLayout& layout, layout::LayoutFit fit, const ByteSink& sink);

// Reads a mesh file's bytes from disk, refusing it as soon as what has been read decides
// that the whole parse would fail: a text format's first NUL byte (OBJ, OFF, ASCII PLY
// whose header is in the first 64 KiB), or an STL
// that is neither binary by its size nor text. So a huge sparse or zero-filled file is
// refused after its first pieces, not once it is all in memory; the ParseError is the
// one read_mesh() would raise. Raises std::system_error when the file cannot be read.
std::string read_mesh_file_bytes(const std::filesystem::path& path, MeshFormat format, const std::string& name);

// Reads a mesh file from disk for tools that work without a repository. The format is
// `format`, else the one `name_for_format` (or the path) names by extension, else the
// one the bytes look like. Raises ParseError for unreadable files, unknown formats and
// bad content, with the path in the message.
Mesh load_mesh_file(const std::filesystem::path& path, std::optional<MeshFormat> format = std::nullopt,
                    std::string_view name_for_format = {});

// The same, with the file's bytes (for a caller that keeps the file's layout).
struct LoadedMesh {
  Mesh mesh;
  std::string bytes;
};
LoadedMesh load_mesh_file_with_bytes(const std::filesystem::path& path, std::optional<MeshFormat> format = std::nullopt,
                                     std::string_view name_for_format = {});

}  // namespace mvcs::core
