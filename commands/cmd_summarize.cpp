#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/JsonWriter.h"
#include "commands/SummaryFormat.h"
#include "vcs/pictures/SummaryImages.h"
#include "commands/UserPaths.h"
#include "core/depgraph/Levels.h"
#include "core/meshflow/Clusters.h"
#include "vcs/base/Error.h"
#include "vcs/history/OperationHistory.h"
#include "vcs/history/PathSummary.h"

namespace mvcs::commands {
namespace {

int meshflow(vcs::Repository& repo, const std::string& path, const std::string& rev, int level, bool json,
             bool quiet) {
  auto h = vcs::operation_history(repo, path, rev);
  auto levels = core::meshflow::cluster_levels(h.ops);
  const auto& clusters = levels[size_t(level)];
  if (json) {
    JsonWriter w;
    w.begin_object().key("levels").begin_array();
    for (int l = 0; l < core::meshflow::kLevels; ++l)
      w.begin_object().field("level", l).field("clusters", uint64_t(levels[size_t(l)].size())).end_object();
    w.end_array().key("clusters").begin_array();
    for (const auto& c : clusters) {
      w.begin_object().key("tags").begin_array();
      for (uint32_t o : c.ops) w.value(h.ops[o].tag);
      w.end_array().key("commits").begin_array();
      uint32_t last = 0xFFFFFFFFu;
      for (uint32_t o : c.ops)
        if (h.commit_of[o] != last) w.value((last = h.commit_of[o], h.commits[last].hex()));
      w.end_array().end_object();
    }
    w.end_array().end_object();
    std::cout << w.str() << "\n";
    return kOk;
  }
  if (quiet) return kOk;
  std::cout << path << ": " << h.ops.size() << " operations in " << h.commits.size() << " commits\n";
  for (int l = 0; l < core::meshflow::kLevels; ++l)
    std::cout << "  level " << l << (l < 10 ? ":  " : ": ") << levels[size_t(l)].size() << " clusters\n";
  std::cout << "\nlevel " << level << ":\n";
  for (size_t k = 0; k < clusters.size(); ++k) {
    const auto& c = clusters[k];
    std::cout << "  " << (k + 1) << ". " << c.op << " (" << c.kind << "), " << c.ops.size()
              << (c.ops.size() == 1 ? " operation" : " operations") << ":";
    size_t shown = 0;
    for (uint32_t o : c.ops) {
      if (shown++ == 8) {
        std::cout << " ...";
        break;
      }
      std::cout << " " << h.ops[o].op;
    }
    std::cout << "  [" << h.commits[h.commit_of[c.ops.front()]].short_hex();
    if (h.commit_of[c.ops.back()] != h.commit_of[c.ops.front()])
      std::cout << ".." << h.commits[h.commit_of[c.ops.back()]].short_hex();
    std::cout << "]\n";
  }
  return kOk;
}

}  // namespace

int cmd_summarize(Args& a) {
  CLI::App app{"Summarize the history of a mesh path as steps (3DFlow, thesis ch. 3), at any level of "
               "detail from every commit down to one step; or cluster its recorded operations (--meshflow).",
               "summarize"};
  std::string path_arg, rev = "HEAD", images;
  std::vector<size_t> steps;
  std::vector<double> weights;
  bool all_levels = false, json = false, quiet = false, use_meshflow = false;
  int level = 10;
  app.add_option("path", path_arg, "The mesh path")->required();
  app.add_option("--steps", steps, "Levels to show, by step count: N[,N...] (clamped to the commit count)")
      ->delimiter(',');
  app.add_flag("--all-levels", all_levels, "Every level, from every commit down to one step");
  app.add_option("--weights", weights, "Cost weights w0,w1,w2,w3 (St, Dt, Sx, Dx; default 2,1,4,14)")
      ->delimiter(',')
      ->expected(4);
  app.add_option("--revision", rev, "Whose history (default HEAD)");
  app.add_option("--images", images, "Render each step of the first level to DIR/step_NN.png, and DIR/summary.png");
  app.add_flag("--meshflow", use_meshflow, "Cluster the recorded operations instead (MeshFlow, thesis ch. 2)");
  app.add_option("--level", level, "With --meshflow: the level whose clusters are shown (0-10, default 10)")
      ->check(CLI::Range(0, 10));
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    std::string path = repo_paths(repo, {path_arg})[0];
    if (use_meshflow) return meshflow(repo, path, rev, level, json, quiet);
    core::depgraph::SummaryOptions o;
    if (!weights.empty()) {
      for (double w : weights)
        if (!(w >= 0)) throw vcs::Error(vcs::ErrorCode::BadInput, "--weights must be four non-negative numbers");
      for (int k = 0; k < 4; ++k) o.weights[size_t(k)] = weights[size_t(k)];
    }
    for (size_t n : steps)
      if (n == 0) throw vcs::Error(vcs::ErrorCode::BadInput, "--steps counts must be at least 1");
    auto s = vcs::summarize_path(repo, path, rev, o);
    size_t n = s.commits.size();
    std::vector<size_t> levels;
    if (all_levels) {
      for (size_t k = n; k >= 1; --k) levels.push_back(k);
    } else if (!steps.empty()) {
      levels = clamp_levels(steps, n);
    } else {
      levels = json ? core::depgraph::displayed_levels(n) : clamp_levels({8}, n);
    }
    if (!images.empty()) {
      TerminalProgress progress(quiet, progress_choice);
      auto files = write_summary_images(s, s.level(levels.front()), images, progress.get());
      if (!quiet && !json) std::cerr << "wrote " << files.size() << " images to " << images << "\n";
    }
    if (json) {
      JsonWriter w;
      write_summary_json(w, s, levels);
      std::cout << w.str() << "\n";
      return kOk;
    }
    if (quiet) return kOk;
    for (size_t k = 0; k < levels.size(); ++k) {
      if (k) std::cout << "\n";
      print_summary(std::cout, s, s.level(levels[k]));
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
