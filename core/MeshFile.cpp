#include "core/MeshFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/MeshCheck.h"
#include "core/ObjFormat.h"
#include "core/ParseError.h"
#include "core/OffFormat.h"
#include "core/PlyFormat.h"
#include "core/StlFormat.h"
#include "core/TextScanner.h"
#include "core/layout/ObjLayout.h"
#include "core/layout/OffLayout.h"
#include "core/layout/PlyLayout.h"
#include "core/layout/StlLayout.h"

namespace mvcs::core {
namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a[i] | 0x20) != (b[i] | 0x20)) return false;
  return true;
}

bool is_obj_statement(std::string_view w) {
  static constexpr std::string_view kStatements[] = {"v",      "vt",  "vn",   "vp",    "f",      "l",
                                                     "p",      "o",   "g",    "s",     "usemtl", "mtllib",
                                                     "cstype", "deg", "curv", "curv2", "surf"};
  for (std::string_view s : kStatements)
    if (w == s) return true;
  return false;
}

// Whether a PLY file's first bytes hold its whole header and it declares the ASCII
// encoding: then the file is text throughout, as OBJ and OFF are. A header that does not
// end within them decides nothing.
bool ply_head_is_ascii(std::string_view head) {
  size_t end = head.find("\nend_header");
  return end != std::string_view::npos && head.substr(0, end).find("\nformat ascii ") != std::string_view::npos;
}

}  // namespace

std::optional<MeshFormat> format_from_path(std::string_view path) {
  size_t slash = path.find_last_of("/\\");
  std::string_view file = slash == std::string_view::npos ? path : path.substr(slash + 1);
  size_t dot = file.rfind('.');
  if (dot == std::string_view::npos || dot == 0) return std::nullopt;
  std::string_view ext = file.substr(dot + 1);
  if (iequals(ext, "obj")) return MeshFormat::Obj;
  if (iequals(ext, "ply")) return MeshFormat::Ply;
  if (iequals(ext, "off")) return MeshFormat::Off;
  if (iequals(ext, "stl")) return MeshFormat::Stl;
  return std::nullopt;
}

std::optional<MeshFormat> sniff_format(std::string_view bytes) {
  if (is_binary_stl_size(bytes)) return MeshFormat::Stl;
  // The first word that is not a comment decides; only the start of the file is read.
  std::string_view head = bytes.substr(0, 1 << 16);
  const std::string name = "<sniff>";
  TextScanner sc(head, name);
  std::string_view line;
  while (sc.next_line(line)) {
    size_t s = 0;
    while (s < line.size() && TextScanner::is_blank(line[s])) ++s;
    if (s == line.size() || line[s] == '#') continue;
    size_t e = s;
    while (e < line.size() && !TextScanner::is_blank(line[e])) ++e;
    std::string_view word = line.substr(s, e - s);
    if (word == "ply") return MeshFormat::Ply;
    if (is_off_keyword(word)) return MeshFormat::Off;
    if (iequals(word, "solid")) return MeshFormat::Stl;
    if (is_obj_statement(word)) return MeshFormat::Obj;
    return std::nullopt;
  }
  return std::nullopt;
}

Mesh read_mesh(std::string_view bytes, MeshFormat format, const std::string& name, const ReadOptions& options) {
  switch (format) {
    case MeshFormat::Obj: return read_obj(bytes, name, options);
    case MeshFormat::Ply: return read_ply(bytes, name, options);
    case MeshFormat::Off: return read_off(bytes, name, options);
    case MeshFormat::Stl: return read_stl(bytes, name, options);
  }
  throw ParseError(name, 0, "unknown mesh format");
}

std::string write_mesh(const Mesh& mesh) {
  switch (mesh.format) {
    case MeshFormat::Obj: return write_obj(mesh);
    case MeshFormat::Ply: return write_ply(mesh);
    case MeshFormat::Off: return write_off(mesh);
    case MeshFormat::Stl: return write_stl(mesh);
  }
  throw std::invalid_argument("unknown mesh format");
}

namespace {

layout::FileLayout extract_with(std::string_view bytes, const Mesh& mesh, const std::vector<layout::NumberStyle>* s) {
  switch (mesh.format) {
    case MeshFormat::Obj: return layout::extract_obj_layout(bytes, mesh, s);
    case MeshFormat::Ply: return layout::extract_ply_layout(bytes, mesh, s);
    case MeshFormat::Off: return layout::extract_off_layout(bytes, mesh, s);
    case MeshFormat::Stl: return layout::extract_stl_layout(bytes, mesh, s);
  }
  return {};
}

constexpr size_t kCheapRetryRecords = 20000;
constexpr size_t kRetryExceptionShare = 64;

// Styles a writer may have used for one stream that the first rows did not show:
// printf's %g and %e with MSVC's three exponent digits ("1e-008"), which only tiny or
// huge values reveal.
std::vector<layout::NumberStyle> alternatives(const layout::NumberStyle& s) {
  using K = layout::NumberStyle::Kind;
  if (s.kind == K::Shortest) return {{K::General, 6, 3}, {K::General, 6, 2}};
  if (s.kind == K::Fixed) return {};
  layout::NumberStyle t = s;
  t.exponent_digits = s.exponent_digits == 3 ? 2 : 3;
  return {t};
}

}  // namespace

layout::FileLayout extract_layout(std::string_view bytes, const Mesh& mesh) {
  layout::FileLayout l;
  try {
    l = extract_with(bytes, mesh, nullptr);
    // Each alternative is a whole extraction again: worth it on small files, or when
    // the exceptions are many enough that a style the samples missed may explain them
    // (an edit's few records written another way are cheaper kept as exceptions).
    const size_t records = mesh.vertex_count() + mesh.texcoord_count() + mesh.normal_count() + mesh.face_count();
    const bool retry = records < kCheapRetryRecords || l.exceptions.size() * kRetryExceptionShare >= records;
    for (size_t i = 0; retry && i < l.styles.size() && !l.exceptions.empty(); ++i) {
      for (const layout::NumberStyle& s : alternatives(l.styles[i])) {
        std::vector<layout::NumberStyle> styles = l.styles;
        styles[i] = s;
        layout::FileLayout alt = extract_with(bytes, mesh, &styles);
        if (alt.exceptions.size() < l.exceptions.size()) l = std::move(alt);
      }
    }
    if (write_mesh(mesh, l, layout::LayoutFit::Own) == bytes) return l;
    if (!l.empty() && write_mesh(mesh) == bytes) return {};
  } catch (const std::invalid_argument&) {
    // A mesh the writer refuses is still kept exactly, as the file's own bytes.
  }
  layout::FileLayout verbatim;
  verbatim.verbatim = true;
  verbatim.items.push_back({layout::Item::Kind::Literal, 0, 0});
  verbatim.literals.emplace_back(bytes);
  return verbatim;
}

namespace {

std::string write_with(const Mesh& mesh, const layout::FileLayout& l, layout::LayoutFit fit, const ByteSink* sink) {
  if (l.verbatim) return hand_on(l.literals.empty() ? std::string() : l.literals.front(), sink);
  if (l.empty()) return hand_on(write_mesh(mesh), sink);
  switch (mesh.format) {
    case MeshFormat::Obj: return layout::write_obj(mesh, l, fit, sink);
    case MeshFormat::Ply: return layout::write_ply(mesh, l, fit, sink);
    case MeshFormat::Off: return layout::write_off(mesh, l, fit, sink);
    case MeshFormat::Stl: return layout::write_stl(mesh, l, fit, sink);
  }
  throw std::invalid_argument("unknown mesh format");
}

}  // namespace

std::string write_mesh(const Mesh& mesh, const layout::FileLayout& l, layout::LayoutFit fit) {
  return write_with(mesh, l, fit, nullptr);
}

void write_mesh(const Mesh& mesh, const layout::FileLayout& l, layout::LayoutFit fit, const ByteSink& sink) {
  write_with(mesh, l, fit, &sink);
}

std::string read_mesh_file_bytes(const std::filesystem::path& path, MeshFormat format, const std::string& name) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), path.string());
  struct Close {
    int fd;
    ~Close() { ::close(fd); }
  } close_it{fd};
  struct stat st;
  if (::fstat(fd, &st) != 0) throw std::system_error(errno, std::generic_category(), path.string());
  uint64_t size = uint64_t(st.st_size);
  bool text = format == MeshFormat::Obj || format == MeshFormat::Off;
  std::string bytes;
  size_t newlines = 0;  // before the piece being read, for the line of a NUL byte
  constexpr size_t kHead = 64 << 10, kPiece = 16 << 20;
  while (bytes.size() < size) {
    size_t at = bytes.size();
    size_t want = size_t(std::min<uint64_t>(size - at, at == 0 ? kHead : kPiece));
    bytes.resize(at + want);
    size_t got = 0;
    while (got < want) {
      ssize_t n = ::read(fd, bytes.data() + at + got, want - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw std::system_error(errno, std::generic_category(), path.string());
      if (n == 0) break;  // shorter than it was: what is there is the file
      got += size_t(n);
    }
    bytes.resize(at + got);
    std::string_view piece = std::string_view(bytes).substr(at);
    if (at == 0 && format == MeshFormat::Stl) check_stl_head(piece, size, name);
    if (at == 0 && format == MeshFormat::Ply) text = ply_head_is_ascii(piece);
    if (text) {
      if (const void* nul = std::memchr(piece.data(), 0, piece.size())) {
        size_t off = size_t(static_cast<const char*>(nul) - bytes.data());
        size_t line = 1 + newlines + size_t(std::count(piece.data(), static_cast<const char*>(nul), '\n'));
        throw ParseError(name, line, TextScanner::nul_message(off));
      }
      newlines += size_t(std::count(piece.begin(), piece.end(), '\n'));
    }
    if (got < want) break;
  }
  return bytes;
}

Mesh load_mesh_file(const std::filesystem::path& path, std::optional<MeshFormat> format,
                    std::string_view name_for_format) {
  return load_mesh_file_with_bytes(path, format, name_for_format).mesh;
}

LoadedMesh load_mesh_file_with_bytes(const std::filesystem::path& path, std::optional<MeshFormat> format,
                                     std::string_view name_for_format) {
  const std::string name = path.string();
  if (!format && !name_for_format.empty()) format = format_from_path(name_for_format);
  if (!format) format = format_from_path(name);
  std::string bytes;
  try {
    if (format) {
      bytes = read_mesh_file_bytes(path, *format, name);
    } else {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw ParseError(name, 0, "cannot open file");
      std::ostringstream buffer;
      buffer << in.rdbuf();
      if (in.bad()) throw ParseError(name, 0, "cannot read file");
      bytes = std::move(buffer).str();
    }
  } catch (const std::system_error& e) {
    throw ParseError(name, 0, e.code() == std::errc::no_such_file_or_directory || e.code() == std::errc::permission_denied
                                  ? "cannot open file"
                                  : "cannot read file");
  }
  if (!format) format = sniff_format(bytes);
  if (!format) throw ParseError(name, 0, "is not a mesh file (.obj, .ply, .off or .stl)");
  Mesh mesh = read_mesh(bytes, *format, name);
  if (std::string problem = mesh_problem(mesh); !problem.empty()) throw ParseError(name, 0, problem);
  return {std::move(mesh), std::move(bytes)};
}

}  // namespace mvcs::core
