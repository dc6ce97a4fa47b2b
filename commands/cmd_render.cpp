#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands/Commands.h"
#include "commands/ImageOptions.h"
#include "commands/UserPaths.h"
#include "core/MeshFile.h"
#include "core/render/Renderer.h"
#include "vcs/base/Error.h"
#include "vcs/history/ReadMeshAt.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::commands {

namespace {

namespace fs = std::filesystem;
using vcs::Error;
using vcs::ErrorCode;

// A work-tree (or any) file, parsed by its extension or, without one, by its bytes.
std::shared_ptr<const core::Mesh> read_mesh_file(const std::string& user_path) {
  return std::make_shared<const core::Mesh>(core::load_mesh_file(user_path));
}

// PATH@REV from a repository. A path may itself hold '@' and a revision may too ("@~1"),
// so every split is tried from the left and the first whose revision resolves wins.
std::shared_ptr<const core::Mesh> read_mesh_revision(const std::string& target) {
  auto repo = open_here();
  std::optional<Error> last_bad_revision;
  for (size_t at = target.find('@'); at != std::string::npos; at = target.find('@', at + 1)) {
    std::string path = target.substr(0, at), rev = target.substr(at + 1);
    if (path.empty() || rev.empty()) continue;
    std::string repo_path = vcs::to_repo_path(repo.work_tree(), fs::current_path(), path);
    try {
      return vcs::read_mesh_at(repo, std::string_view(rev), repo_path);
    } catch (const Error& e) {
      if (e.code() != ErrorCode::BadRevision) throw;
      last_bad_revision = e;
    }
  }
  if (last_bad_revision) throw *last_bad_revision;
  throw Error(ErrorCode::BadInput, "'" + target + "' is neither a file nor PATH@REVISION");
}

}  // namespace

int cmd_render(Args& a) {
  CLI::App app{"Render a mesh to a PNG image: PATH (a file, in a repository or not) or PATH@REV (the mesh "
               "stored at PATH in revision REV, e.g. part.obj@HEAD~2).", "render"};
  std::string target, output;
  ImageOptions image;
  bool quiet = false, no_edges = false;
  app.add_option("target", target, "PATH or PATH@REV")->required();
  app.add_option("-o,--output", output, "The PNG file to write")->required();
  add_image_options(app, image);
  app.add_flag("--no-edges", no_edges, "Do not draw polygon edges");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    core::render::RenderOptions o = render_options(image);
    o.edges = !no_edges;
    check_image_path(output);
    std::error_code ec;
    std::shared_ptr<const core::Mesh> mesh;
    fs::file_status st = fs::status(target, ec);
    if (fs::is_regular_file(st)) mesh = read_mesh_file(target);
    else if (fs::is_directory(st)) throw Error(ErrorCode::BadInput, "'" + target + "' is a directory, not a mesh file");
    else if (target.find('@') != std::string::npos) mesh = read_mesh_revision(target);
    else throw Error(ErrorCode::NotFound, "'" + target + "' does not exist (to render a stored version, use PATH@REV)");

    core::render::Panel panel;
    panel.mesh = mesh.get();
    panel.caption = target + "  (" + std::to_string(mesh->face_count()) + " faces)";
    core::render::Image image = core::render::render({panel}, {}, o);
    write_image(output, image);
    if (!quiet) std::cout << "wrote " << output << " (" << o.width << "x" << o.height << ")\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
