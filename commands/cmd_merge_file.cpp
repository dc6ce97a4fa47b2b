#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands/Commands.h"
#include "commands/JsonWriter.h"
#include "commands/MergeReport.h"
#include "core/MeshFile.h"
#include "core/merge/ConflictSides.h"
#include "core/merge/MergedFile.h"
#include "core/merge/MeshMerge.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/repo/MergeTolerance.h"

namespace mvcs::commands {
namespace {

namespace fs = std::filesystem;

void print_text(const std::string& label, const core::merge::MergeResult& r, bool quiet) {
  for (const auto& c : r.conflicts)
    std::cout << "CONFLICT " << c.number << " in " << label << ": base " << c.base_faces << " faces, ours "
              << c.ours_faces << " faces, theirs " << c.theirs_faces << " faces, box " << box_text(c.box) << " (took "
              << (c.taken == core::merge::Side::Ours ? "ours" : "theirs") << ")\n";
  if (quiet) return;
  std::cout << label << ": " << (r.clean() ? "merged cleanly" : "merged with conflicts") << ", "
            << r.mesh.face_count() << " faces, " << r.mesh.vertex_count() << " vertices (" << r.ours_groups
            << " edit groups in ours, " << r.theirs_groups << " in theirs, " << r.identical_regions
            << " identical, " << r.conflicts.size() << " conflicts)\n";
}

void print_json(const std::string& out_path, const core::merge::MergeResult& r) {
  JsonWriter w;
  w.begin_object()
      .field("clean", r.clean())
      .path_field("output", out_path)
      .field("vertices", uint64_t(r.mesh.vertex_count()))
      .field("faces", uint64_t(r.mesh.face_count()))
      .field("ours_groups", uint64_t(r.ours_groups))
      .field("theirs_groups", uint64_t(r.theirs_groups))
      .field("identical_regions", uint64_t(r.identical_regions))
      .key("conflicts")
      .begin_array();
  for (const auto& c : r.conflicts) {
    w.begin_object();
    write_conflict_fields(w, c);
    w.field("taken", c.taken == core::merge::Side::Ours ? "ours" : "theirs").end_object();
  }
  w.end_array().end_object();
  std::cout << w.str() << "\n";
}

}  // namespace

int cmd_merge_file(Args& a) {
  CLI::App app{"Three-way merge of mesh files, element by element (MeshGit), without a repository.\n"
               "  mvcs merge-file BASE OURS THEIRS -o OUT\n"
               "  mvcs merge-file --git-driver %O %A %B %P   (git merge driver: result to %A)\n"
               "Edits of the two sides that touch different parts of BASE are both applied, and the\n"
               "result keeps OURS' file (its layout, vertex order and numbers). Where both touched\n"
               "the same part differently, the conflict is listed and an OBJ result holds both\n"
               "sides there, in groups mvcs-conflict-N-ours and mvcs-conflict-N-theirs (other\n"
               "formats hold ours). Exit status: 0 clean, 1 conflicts (OUT is still written), 2 error.",
               "merge-file"};
  std::vector<std::string> operands;
  std::string out_path;
  bool json = false, driver = false, quiet = false, take_theirs = false;
  app.add_option("operands", operands, "BASE OURS THEIRS, or with --git-driver %O %A %B [%P]");
  app.add_option("-o,--output", out_path, "Where to write the merged mesh (in OURS' file layout, or OUT's extension's)");
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  app.add_flag("--theirs", take_theirs, "Take theirs, not ours, for every conflict (still exit 1)");
  app.add_flag("--git-driver", driver, "Run as git's merge driver: %O %A %B %P; writes %A");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    std::vector<std::string> args = operands;
    args.insert(args.end(), a.after_dashdash.begin(), a.after_dashdash.end());
    std::string name_for_format, label;
    if (driver) {
      if (args.size() < 3 || args.size() > 4)
        throw CLI::ValidationError("--git-driver", "expects %O %A %B and optionally %P (got " +
                                                       std::to_string(args.size()) + " arguments)");
      if (!out_path.empty()) throw CLI::ValidationError("--git-driver", "writes %A; -o is not allowed");
      out_path = args[1];
      if (args.size() == 4) name_for_format = args[3];
      label = args.size() == 4 ? args[3] : args[1];
    } else {
      if (args.size() != 3) throw CLI::ValidationError("operands", "needs BASE OURS THEIRS");
      if (out_path.empty()) throw CLI::ValidationError("-o", "is required: where to write the merged mesh");
      label = out_path;
    }
    // git's temporary files have no useful extension: %P names the format, else the content.
    core::Mesh base = core::load_mesh_file(args[0], std::nullopt, name_for_format);
    core::LoadedMesh ours = core::load_mesh_file_with_bytes(args[1], std::nullopt, name_for_format);
    core::Mesh theirs = core::load_mesh_file(args[2], std::nullopt, name_for_format);
    core::merge::MergeOptions options;
    options.tolerance = vcs::merge_tolerance_at(fs::current_path());  // defaults outside an mvcs repository
    if (take_theirs) options.conflict_default = core::merge::Side::Theirs;
    core::merge::MergeResult r = core::merge::merge_meshes(base, ours.mesh, theirs, options);
    std::string bytes;
    try {
      auto f = driver ? std::nullopt : core::format_from_path(out_path);
      if (f && *f != r.mesh.format) {  // -o names another format: its canonical form
        r.mesh.format = *f;
        r.mesh.encoding = core::Encoding::Ascii;
        r.mesh.ply = {};
        bytes = core::write_mesh(r.mesh);
      } else {  // the merge keeps ours' file: its layout, order and numbers
        const core::layout::FileLayout layout = core::extract_layout(ours.bytes, ours.mesh);
        if (!r.clean() && !take_theirs && r.mesh.format == core::MeshFormat::Obj) {  // both sides, in groups
          core::merge::BothSides both = core::merge::with_both_sides(r, ours.mesh, theirs);
          bytes = core::merge::merged_file(both.mesh, both.from_ours, ours.mesh, layout).bytes;
        } else {
          bytes = core::merge::merged_file(r.mesh, r.from_ours, ours.mesh, layout).bytes;
        }
      }
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(out_path + ": cannot write the merged mesh in this format: " + e.what());
    }
    vcs::write_file_atomic(out_path, bytes);
    if (json) print_json(out_path, r);
    else print_text(label, r, quiet);
    return r.clean() ? kOk : kNo;
  });
}

}  // namespace mvcs::commands
