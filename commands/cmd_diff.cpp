#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/Commands.h"
#include "commands/ImageOptions.h"
#include "commands/JsonWriter.h"
#include "commands/MergeReport.h"
#include "commands/MeshDiffFormat.h"
#include "commands/PathDiffFormat.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "core/MeshFile.h"
#include "core/matching/MeshDiff.h"
#include "core/merge/MeshMerge.h"
#include "core/render/DiffPicture.h"
#include "core/render/ThreeWayPicture.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/history/Diff.h"
#include "vcs/pictures/PictureTitle.h"
#include "vcs/repo/MergeTolerance.h"

namespace mvcs::commands {
namespace {

void write_json(const std::vector<vcs::PathDiff>& diffs) {
  JsonWriter w;
  w.begin_object().key("files").begin_array();
  for (const auto& d : diffs) {
    w.begin_object().path_field("path", d.path).field("status", diff_status_name(d.kind)).field("mesh", d.mesh_diff.has_value());
    if (d.kind == vcs::PathChange::Kind::Renamed) w.path_field("from", d.from);
    if (!d.unreadable.empty()) w.field("unreadable", d.unreadable);
    if (d.same_mesh != vcs::SameMesh::No) w.field("same_mesh", same_mesh_name(d.same_mesh));
    if (d.mesh_diff) {
      write_mesh_diff_fields(w, *d.mesh_diff);
    } else if (d.unreadable.empty()) {
      w.field("old_bytes", uint64_t(d.old_file ? d.old_file->bytes.size() : 0));
      w.field("new_bytes", uint64_t(d.new_file ? d.new_file->bytes.size() : 0));
    }
    w.end_object();
  }
  w.end_array().end_object();
  std::cout << w.str() << "\n";
}

// Files as a picture names them: their common directory (as shown_path gives it; "."
// for the current one) and each file's path below it, so that captions stay short.
std::pair<std::string, std::vector<std::string>> shown_files(const std::vector<std::string>& files) {
  std::vector<std::filesystem::path> shown;
  for (const auto& f : files) shown.push_back(shown_path(f));
  std::filesystem::path common = shown[0].parent_path();
  for (const auto& p : shown)
    while (!common.empty() && std::mismatch(common.begin(), common.end(), p.begin(), p.end()).first != common.end())
      common = common.parent_path();
  std::vector<std::string> names;
  for (const auto& p : shown) names.push_back(ascii(p.lexically_relative(common.empty() ? "." : common).generic_string()));
  return {ascii(common.empty() ? "." : common.generic_string()), names};
}

// The files' names alone when those tell them apart (captions under narrow panels),
// else `names` as they are.
std::vector<std::string> short_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(std::filesystem::path(n).filename().string());
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = i + 1; j < out.size(); ++j)
      if (out[i] == out[j]) return names;
  return out;
}

// What a diff picture shows: the path, the two sides in the title ("1a2b3c4 'subject'",
// "work tree"), the captions (default: a side up to its subject), the view.
struct DiffTitle {
  std::string path, old_side, new_side, old_caption = {}, new_caption = {};
};

void write_diff_image(const std::string& out, const core::Mesh& a, const core::Mesh& b,
                      const core::matching::MeshDiff& d, const ImageOptions& image, const DiffTitle& what) {
  auto caption = [](const std::string& given, const std::string& side) {
    return given.empty() ? side.substr(0, side.find(" '")) : given;
  };
  std::string original = caption(what.old_caption, what.old_side), derivative = caption(what.new_caption, what.new_side);
  std::string note;
  if (!d.alignment.empty()) {
    original += ", aligned";
    note = "aligned: " + ascii(d.alignment.whole ? transform_reading(d.alignment.transforms[0].transform)
                                                 : transform_summary(d.alignment));
  }
  core::render::RenderOptions o = render_options(image);
  o.title = {"diff of " + ascii(what.path),
             "from " + ascii(what.old_side) + " to " + ascii(what.new_side) + ", " + core::render::view_name(o.view)};
  write_image(out, core::render::render_two_way(a, b, d, o, ascii(original), ascii(derivative), note));
}

// A side of a repository diff as the picture names it.
std::string side_label(vcs::Repository& repo, const vcs::DiffSide& side) {
  using K = vcs::DiffSide::Kind;
  switch (side.kind) {
    case K::WorkTree: return "work tree";
    case K::Index: return "index";
    case K::Empty: return "nothing";
    case K::Commit: break;
  }
  return vcs::commit_label(repo, std::string_view(side.revision));
}

// GIT_EXTERNAL_DIFF: path old-file old-hex old-mode new-file new-hex new-mode. git
// treats any non-zero exit as a failed driver, so this always exits 0 once it printed;
// a file that is no mesh gets git's own line for files it does not diff.
int git_driver(const std::vector<std::string>& args, const core::matching::MatchOptions& matching,
               const core::matching::DiffOptions& options) {
  if (args.size() != 7)
    throw CLI::ValidationError("--git-driver", "expects git's 7 arguments: path old-file old-hex old-mode new-file "
                                               "new-hex new-mode (got " + std::to_string(args.size()) + ")");
  const std::string& path = args[0];
  if (!core::format_from_path(path)) {
    auto side = [&](const std::string& file, const char* prefix) { return file == "/dev/null" ? file : prefix + path; };
    std::cout << "diff --git a/" << path << " b/" << path << "\nBinary files " << side(args[1], "a/") << " and "
              << side(args[4], "b/") << " differ\n";
    return kOk;
  }
  auto load = [&](const std::string& file) -> std::optional<core::Mesh> {
    if (file == "/dev/null") return std::nullopt;
    return core::load_mesh_file(file, std::nullopt, path);
  };
  auto a = load(args[1]), b = load(args[4]);
  core::Mesh empty;
  auto d = core::matching::diff_meshes(a ? *a : empty, b ? *b : empty, matching, options);
  std::string line = mesh_diff_summary(path, d);
  if (!a) line += " (new mesh)";
  if (!b) line += " (mesh deleted)";
  std::cout << "mvcs diff " << path << "\n" << line << "\n";
  return kOk;
}

// --image with vcs::diff's result: into a directory (a path ending in '/', or one that
// is a directory; it must exist) one picture per changed mesh, DIR/PATH.png; else the first changed
// mesh's, saying which when there are more.
void write_diff_images(const std::string& image_path, const ImageOptions& image,
                       const std::vector<vcs::PathDiff>& diffs, const std::string& old_side, const std::string& new_side) {
  std::vector<const vcs::PathDiff*> meshes;
  for (const auto& d : diffs)
    if (d.mesh_diff && d.old_file && d.new_file && d.old_file->mesh && d.new_file->mesh) meshes.push_back(&d);
  if (meshes.empty()) throw CLI::ValidationError("--image", "no mesh differs on both sides");
  std::error_code ec;
  const bool into_dir = image_path.back() == '/' || std::filesystem::is_directory(image_path, ec);
  auto draw = [&](const vcs::PathDiff& d, const std::string& out) {
    write_diff_image(out, *d.old_file->mesh_data, *d.new_file->mesh_data, *d.mesh_diff, image,
                     {d.path, old_side, new_side});
  };
  if (!into_dir) {
    draw(*meshes[0], image_path);
    if (meshes.size() > 1)
      std::cerr << "--image: drew " << meshes[0]->path << ", the first of " << meshes.size()
                << " changed meshes (--image DIR/ draws each, or name one with -- PATH)\n";
    return;
  }
  if (!std::filesystem::is_directory(image_path, ec))
    throw vcs::Error(vcs::ErrorCode::NotFound, "cannot write pictures into '" + image_path + "': no such directory");
  for (const auto* d : meshes) {
    std::filesystem::path out = std::filesystem::path(image_path) / (d->path + ".png");
    std::filesystem::create_directories(out.parent_path(), ec);
    if (ec) throw vcs::Error(vcs::ErrorCode::Io, "cannot make '" + out.parent_path().string() + "': " + ec.message());
    draw(*d, out.string());
  }
}

// --three-way BASE OURS THEIRS: the merge's groups, identical regions and conflicts,
// and with --image its picture. Exit 0 clean, 1 conflicts.
int three_way(const std::vector<std::string>& files, const std::string& image_path, const ImageOptions& image,
              bool quiet) {
  if (files.size() != 3) throw CLI::ValidationError("--three-way", "needs exactly three files: BASE OURS THEIRS");
  auto render = image_path.empty() ? core::render::RenderOptions{} : render_options(image);  // bad --size: before the work
  core::Mesh base = core::load_mesh_file(files[0]);
  core::Mesh ours = core::load_mesh_file(files[1]);
  core::Mesh theirs = core::load_mesh_file(files[2]);
  core::merge::MergeOptions options;
  options.tolerance = vcs::merge_tolerance_at(std::filesystem::current_path());
  auto r = core::merge::merge_meshes(base, ours, theirs, options);
  if (!image_path.empty()) {
    auto [where, names] = shown_files(files);
    render.title = {"three-way merge" + (where == "." ? std::string() : " of files in " + where) + ", " +
                        core::render::view_name(render.view),
                    "base " + names[0] + ", ours " + names[1] + ", theirs " + names[2]};
    for (auto& line : render.title) line = ascii(line);
    write_image(image_path, core::render::render_three_way(base, ours, theirs, r, render));
  }
  for (const auto& c : r.conflicts)
    std::cout << "CONFLICT " << c.number << ": base " << c.base_faces << " faces, ours " << c.ours_faces
              << " faces, theirs " << c.theirs_faces << " faces, box " << box_text(c.box) << "\n";
  if (!quiet)
    std::cout << files[0] << " -> " << files[1] << " | " << files[2] << ": " << r.ours_groups
              << " edit groups in ours, " << r.theirs_groups << " in theirs, " << r.identical_regions
              << " identical, " << (r.clean() ? "no conflicts (merges cleanly)" : std::to_string(r.conflicts.size()) + " conflicts")
              << "; merged " << r.mesh.face_count() << " faces, " << r.mesh.vertex_count() << " vertices\n";
  return r.clean() ? kOk : kNo;
}

}  // namespace

int cmd_diff(Args& a) {
  CLI::App app{"Show what changed between meshes, matched element by element (MeshGit).\n"
               "  mvcs diff                  work tree vs index\n"
               "  mvcs diff --cached [REV]   index vs REV (default HEAD)\n"
               "  mvcs diff REV              work tree vs REV\n"
               "  mvcs diff A B | A..B       commit A vs commit B\n"
               "  mvcs diff --no-index F G   any two mesh files, no repository\n"
               "  mvcs diff --three-way BASE OURS THEIRS [--image out.png]\n"
               "                             three mesh files, no repository: what a merge of\n"
               "                             OURS and THEIRS into BASE does; exit 1 on conflicts\n"
               "With --ignore-attributes (like git diff -w) only geometry and topology count.\n"
               "A mesh turned, rescaled, mirrored or moved as a whole (or part by part) is aligned first;\n"
               "the transform is stated once and moves are measured in the aligned frame (--no-align: not).\n"
               "Exit status: 0 no differences (no conflicts), 1 differences (conflicts), 2 error.",
               "diff"};
  std::vector<std::string> operands;
  bool json = false, no_index = false, three_way_files = false, cached = false, quiet = false, driver = false, exit_code = false;
  bool ignore_attributes = false, no_align = false, stat = false, name_only = false, name_status = false;
  std::string image_path;
  ImageOptions image;
  app.add_option("operands", operands, "Revisions, or with --no-index the two files, or with --three-way the three");
  app.add_flag("--cached,--staged", cached, "Compare the index with a commit (default HEAD)");
  app.add_flag("--no-index", no_index, "Compare two mesh files (any supported format) outside any repository");
  app.add_flag("--three-way", three_way_files,
               "Three-way diff of BASE OURS THEIRS (any supported formats), no repository: edit groups per "
               "side, identical regions and conflicts; with --image, the picture (ours orange, theirs sky blue, "
               "conflicts yellow, merged result beside)");
  app.add_flag("--ignore-attributes", ignore_attributes,
               "Geometry and topology only (like git diff -w): texcoords, normals, colours and other vertex "
               "and face values, materials, groups, objects and smoothing are not compared; a mesh that "
               "differs only in those (or in formatting or element order) is no difference");
  app.add_flag("--no-align", no_align,
               "Match in the meshes' own frames: do not look for a turn, scale, mirror or move of the whole "
               "mesh or of its parts before matching");
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  app.add_flag("--stat", stat, "git's diffstat: per path, faces added and deleted (matched), then the totals");
  app.add_flag("--name-only", name_only, "Only the names of the paths that differ");
  app.add_flag("--name-status", name_status, "Names with git's status letters: A, D, M, R<score>");
  app.add_option("--image", image_path,
                 "Render the diff of a mesh, or the three-way diff, to this PNG; with several changed meshes "
                 "the first (it says which), or with DIR/ one picture per mesh, DIR/PATH.png");
  add_image_options(app, image);
  app.add_flag("--git-driver", driver, "Run as git's external diff driver (GIT_EXTERNAL_DIFF's 7 arguments)");
  app.add_flag("--exit-code", exit_code, "Accepted for git compatibility: the exit status always tells");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    std::error_code dir_ec;
    const bool image_dir = !image_path.empty() && (image_path.back() == '/' || std::filesystem::is_directory(image_path, dir_ec));
    if (!image_path.empty() && !image_dir) check_image_path(image_path);
    if (three_way_files) {
      if (no_index || cached || json || driver || ignore_attributes || no_align || !a.after_dashdash.empty())
        throw CLI::ValidationError("--three-way", "takes three files and only --image, --size, --view, -q");
      if (image_dir) throw CLI::ValidationError("--image", "with --three-way names one PNG file, not a directory");
      return three_way(operands, image_path, image, quiet);
    }
    core::matching::MatchOptions matching;
    matching.align.enabled = !no_align;
    // Outside a repository (files, git's driver) the tolerance is the default one.
    auto file_options = [&] {
      return core::matching::DiffOptions{vcs::merge_tolerance_at(std::filesystem::current_path()), ignore_attributes};
    };
    if (driver) {
      std::vector<std::string> args = operands;
      args.insert(args.end(), a.after_dashdash.begin(), a.after_dashdash.end());
      return git_driver(args, matching, file_options());
    }
    if (no_index) {
      if (operands.size() != 2) throw CLI::ValidationError("--no-index", "needs exactly two files");
      if (image_dir) throw CLI::ValidationError("--image", "with --no-index names one PNG file, not a directory");
      auto ma = core::load_mesh_file(operands[0]);
      auto mb = core::load_mesh_file(operands[1]);
      auto d = core::matching::diff_meshes(ma, mb, matching, file_options());
      auto same = vcs::SameMesh::No;
      if (d.unchanged() && !ignore_attributes && vcs::read_file(operands[0]) != vcs::read_file(operands[1]))
        same = vcs::same_mesh_kind(ma, mb);
      if (!image_path.empty()) {
        auto [where, names] = shown_files({operands[0], operands[1]});
        auto captions = short_names(names);
        write_diff_image(image_path, ma, mb, d, image,
                         {where == "." ? "two files" : "files in " + where, names[0], names[1], captions[0], captions[1]});
      }
      if (json) {
        JsonWriter w;
        w.begin_object();
        if (same != vcs::SameMesh::No) w.field("same_mesh", same_mesh_name(same));
        write_mesh_diff_fields(w, d);
        w.end_object();
        std::cout << w.str() << "\n";
      } else if (!quiet) {
        std::cout << (same != vcs::SameMesh::No ? same_mesh_line(operands[1], same)
                                                            : mesh_diff_summary(operands[1], d))
                  << "\n";
      }
      return d.unchanged() && same == vcs::SameMesh::No ? kOk : kNo;
    }

    vcs::DiffRequest req;
    using K = vcs::DiffSide::Kind;
    std::vector<std::string> revs = operands;
    if (revs.size() == 1 && revs[0].find("..") != std::string::npos) {
      auto dots = revs[0].find("..");
      std::string lhs = revs[0].substr(0, dots), rhs = revs[0].substr(dots + 2);
      revs = {lhs.empty() ? "HEAD" : lhs, rhs.empty() ? "HEAD" : rhs};
    }
    // Two commits need no work tree, so they also diff in a bare repository.
    auto repo = revs.size() == 2 && !cached ? open_here_any() : open_here();
    if (revs.size() > 2) throw CLI::ValidationError("operands", "at most two revisions (paths go after --)");
    if (cached) {
      if (revs.size() > 1) throw CLI::ValidationError("--cached", "takes at most one revision");
      req.old_side = {K::Commit, revs.empty() ? "HEAD" : revs[0]};
      req.new_side = {K::Index, {}};
    } else if (revs.size() == 1) {
      req.old_side = {K::Commit, revs[0]};
      req.new_side = {K::WorkTree, {}};
    } else if (revs.size() == 2) {
      req.old_side = {K::Commit, revs[0]};
      req.new_side = {K::Commit, revs[1]};
    }
    req.paths = repo_paths(repo, a.after_dashdash);
    req.ignore_attributes = ignore_attributes;
    req.matching = matching;
    TerminalProgress progress(quiet || json, progress_choice);
    auto diffs = vcs::diff(repo, req, progress.get());
    if (!image_path.empty())
      write_diff_images(image_path, image, diffs, side_label(repo, req.old_side), side_label(repo, req.new_side));
    if (json)
      write_json(diffs);
    else if (quiet)
      ;
    else if (name_only)
      for (const auto& d : diffs) std::cout << d.path << "\n";
    else if (name_status)
      for (const auto& d : diffs) std::cout << name_status_line(d) << "\n";
    else if (stat && !diffs.empty())
      print_diff_stat(std::cout, diffs);
    else
      for (const auto& d : diffs) std::cout << diff_summary_line(d) << "\n";
    return diffs.empty() ? kOk : kNo;
  });
}

}  // namespace mvcs::commands
