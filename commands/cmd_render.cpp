#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands/Commands.h"
#include "commands/RevisionPath.h"
#include "commands/ImageOptions.h"
#include "commands/UserPaths.h"
#include "core/MeshFile.h"
#include "core/render/Renderer.h"
#include "vcs/base/Error.h"
#include "vcs/history/ReadMeshAt.h"
#include "vcs/pictures/PictureTitle.h"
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

// REV:PATH or PATH@REV from a repository; `shown` becomes "PATH at 1a2b3c4 'subject'".
std::shared_ptr<const core::Mesh> read_mesh_revision(const std::string& target, std::string& shown) {
  auto repo = open_here();
  return read_revision_path(repo, target, [&](const std::string& rev, const std::string& path) {
    auto mesh = vcs::read_mesh_at(repo, std::string_view(rev), path);
    shown = path + " at " + vcs::commit_label(repo, std::string_view(rev));
    return mesh;
  });
}

}  // namespace

int cmd_render(Args& a) {
  CLI::App app{"Render a mesh to a PNG image: PATH (a file, in a repository or not) or REV:PATH (the mesh "
               "stored at PATH in revision REV, e.g. HEAD~2:part.obj; PATH@REV also works).", "render"};
  std::string target, output;
  ImageOptions image;
  bool quiet = false, no_edges = false;
  app.add_option("target", target, "PATH, REV:PATH or PATH@REV")->required();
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
    std::string shown = shown_path(target);
    if (fs::is_regular_file(st)) mesh = read_mesh_file(target);
    else if (fs::is_directory(st)) throw Error(ErrorCode::BadInput, "'" + target + "' is a directory, not a mesh file");
    else if (target.find_first_of(":@") != std::string::npos) mesh = read_mesh_revision(target, shown);
    else throw Error(ErrorCode::NotFound, "'" + target + "' does not exist (to render a stored version, use REV:PATH)");

    core::render::Panel panel;
    panel.mesh = mesh.get();
    panel.caption = std::to_string(mesh->face_count()) + " faces";
    o.title = {shown + ", " + core::render::view_name(o.view)};
    core::render::Image image = core::render::render({panel}, {}, o);
    write_image(output, image);
    if (!quiet) std::cout << "wrote " << output << " (" << o.width << "x" << o.height << ")\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
