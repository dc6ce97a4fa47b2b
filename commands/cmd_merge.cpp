#include <iostream>

#include "commands/Commands.h"
#include "commands/HookEnvironment.h"
#include "commands/Identity.h"
#include "commands/ImageOptions.h"
#include "commands/MergeReport.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "core/render/Image.h"
#include "vcs/ops/Merge.h"
#include "vcs/pictures/MergeImage.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::commands {

int cmd_merge(Args& a) {
  CLI::App app{"Join another branch's history into the current branch. Fast-forwards when it can; "
               "otherwise merges each path three-way against the merge base, meshes region by region, "
               "and commits with two parents. Stops on conflicts (exit 1) with the merge in progress: "
               "'mvcs status' lists them, 'mvcs resolve' and 'mvcs add' settle them, "
               "'--continue' commits and '--abort' undoes.", "merge"};
  std::string rev, message, strategy_option, image_path, image_mesh;
  ImageOptions image;
  bool no_ff = false, cont = false, abort = false, no_verify = false, quiet = false, no_stat = false;
  app.add_option("revision", rev, "The branch or commit to merge");
  app.add_option("-m,--message", message, "The merge commit's message (default: \"Merge branch 'REV'\")");
  app.add_flag("--no-ff", no_ff, "Make a merge commit even when a fast-forward is possible");
  app.add_option("-X,--strategy-option", strategy_option, "ours|theirs: settle mesh and file conflicts with that side")
      ->check(CLI::IsMember({"ours", "theirs"}));
  app.add_flag("--continue", cont, "Commit the merge in progress once every path is settled");
  app.add_flag("--abort", abort, "Undo the merge in progress: HEAD, index and work files as before it");
  app.add_flag("--no-verify", no_verify, "Skip the pre-merge-commit hook");
  app.add_flag("-n,--no-stat", no_stat, "No diffstat at the end (as git's -n)");
  bool with_stat = false;
  app.add_flag("--stat", with_stat, "A diffstat at the end (the default)");
  app.add_option("--image", image_path,
                 "Also draw the three-way picture of a mesh both sides changed to this PNG: base, ours "
                 "(orange), theirs (sky blue), merged; conflicts yellow");
  app.add_option("--image-path", image_mesh, "With --image: which mesh to draw (default: the first merged)");
  add_image_options(app, image);
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    if (!image_path.empty() && rev.empty()) throw CLI::ValidationError("--image", "needs REV (a merge to draw)");
    auto render = image_path.empty() ? core::render::RenderOptions{} : render_options(image);  // bad --size: before merging
    if (!image_path.empty()) check_image_path(image_path);
    if (int(cont) + int(abort) + int(!rev.empty()) != 1)
      throw CLI::ValidationError("give exactly one of REV, --continue and --abort");
    auto repo = open_here();
    if (abort) {
      vcs::abort_merge(repo);
      if (!quiet) std::cout << "Merge aborted; HEAD, the index and the merged files are as before it.\n";
      return kOk;
    }
    vcs::MergeOptions o;
    if (!message.empty()) o.message = message;
    o.no_ff = no_ff;
    if (!strategy_option.empty())
      o.favour = strategy_option == "ours" ? core::merge::Side::Ours : core::merge::Side::Theirs;
    o.author = o.committer = identity_if_known(repo);
    o.verify = !no_verify;
    o.hook_env = hook_environment();
    TerminalProgress progress(quiet, progress_choice);
    vcs::MergeResult r = cont ? vcs::continue_merge(repo, o) : vcs::merge(repo, rev, o, progress.get());
    int code = print_merge(r, quiet, !no_stat);
    if (!image_path.empty()) {
      if (r.kind != vcs::MergeResult::Kind::Merged && r.kind != vcs::MergeResult::Kind::Conflicted &&
          r.kind != vcs::MergeResult::Kind::HookRefused) {
        std::cerr << "mvcs: --image: nothing was merged three-way, so no picture was drawn\n";
        return code;
      }
      std::optional<std::string> which;
      if (!image_mesh.empty()) which = vcs::to_repo_path(repo.work_tree(), std::filesystem::current_path(), image_mesh);
      vcs::MergeImage picture = vcs::merge_image(repo, r, which, o, render);
      write_image(image_path, picture.image);
      if (!quiet) {
        std::cout << "wrote " << image_path << " (" << picture.path << ")\n";
        for (const auto& p : picture.others) std::cout << "  (also merged on both sides: " << p << "; --image-path draws it)\n";
      }
    }
    return code;
  });
}

}  // namespace mvcs::commands
