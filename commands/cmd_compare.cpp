#include <charconv>
#include <iomanip>
#include <iostream>

#include "commands/Commands.h"
#include "commands/ImageOptions.h"
#include "commands/JsonWriter.h"
#include "commands/SummaryLog.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "core/crosscomp/Isomap.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/base/Error.h"
#include "vcs/ops/CompareWorkflows.h"
#include "vcs/pictures/CompareImages.h"

namespace mvcs::commands {
namespace {

using vcs::WorkflowComparison;

// REF:N as a workflow and a snapshot index; Error(BadInput) when it names none.
std::pair<size_t, size_t> snapshot_named(const WorkflowComparison& c, const std::string& spec, const char* option) {
  auto colon = spec.rfind(':');
  size_t n = 0;
  if (colon == std::string::npos ||
      std::from_chars(spec.data() + colon + 1, spec.data() + spec.size(), n).ptr != spec.data() + spec.size() ||
      colon + 1 == spec.size())
    throw vcs::Error(vcs::ErrorCode::BadInput, std::string(option) + " takes REF:N (N from 0), not '" + spec + "'");
  std::string ref = spec.substr(0, colon);
  for (size_t w = 0; w < c.workflows.size(); ++w)
    if (c.workflows[w].ref == ref) {
      if (n >= c.workflows[w].commits.size())
        throw vcs::Error(vcs::ErrorCode::BadInput, std::string(option) + " " + spec + ": '" + ref + "' has " +
                                                       std::to_string(c.workflows[w].commits.size()) + " snapshots");
      return {w, n};
    }
  throw vcs::Error(vcs::ErrorCode::BadInput, std::string(option) + " " + spec + ": '" + ref + "' is not compared");
}

void write_json(const WorkflowComparison& c) {
  JsonWriter w;
  w.begin_object().key("workflows").begin_array();
  for (const auto& wf : c.workflows) {
    w.begin_object().field("ref", wf.ref).key("commits").begin_array();
    for (const auto& id : wf.commits) w.value(id.hex());
    w.end_array().end_object();
  }
  w.end_array().key("labels").begin_object();
  w.field("global", uint64_t(c.result.labels.global)).field("local", uint64_t(c.result.labels.local)).end_object();
  w.key("distance").begin_array();
  const size_t n = c.result.size();
  for (size_t i = 0; i < n; ++i) {
    w.begin_array();
    for (size_t j = 0; j < n; ++j) w.value(c.result.at(i, j));
    w.end_array();
  }
  w.end_array().end_object();
  std::cout << w.str() << "\n";
}

void write_closest(const WorkflowComparison& c, size_t from, size_t index, bool json) {
  const auto& r = c.result;
  const size_t row = r.first[from] + index;
  JsonWriter w;
  w.begin_object().key("closest").begin_array();
  if (!json)
    std::cout << "closest to " << c.workflows[from].ref << ":" << index << " ("
              << c.workflows[from].commits[index].short_hex() << "):\n";
  for (size_t k = 0; k < c.workflows.size(); ++k) {
    if (k == from) continue;
    size_t j = r.closest(row, k), i = j - r.first[k];
    const auto& id = c.workflows[k].commits[i];
    if (json)
      w.begin_object().field("ref", c.workflows[k].ref).field("index", uint64_t(i)).field("commit", id.hex())
          .field("distance", r.at(row, j)).end_object();
    else
      std::cout << "  " << c.workflows[k].ref << ":" << i << " (" << id.short_hex() << ")  " << std::fixed
                << std::setprecision(4) << r.at(row, j) << "  " << c.workflows[k].operations[i] << "\n";
  }
  w.end_array().end_object();
  if (json) std::cout << w.str() << "\n";
}

bool ends_with(const std::string& s, std::string_view end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

void write_embedding(const WorkflowComparison& c, const std::string& out) {
  std::vector<size_t> group;
  for (size_t i = 0; i < c.result.size(); ++i) group.push_back(c.result.workflow_of(i));
  auto points = core::crosscomp::isomap(c.result.distance, group);
  if (ends_with(out, ".png")) {
    write_image(out, vcs::embed_image(c, points));
    return;
  }
  JsonWriter w;
  w.begin_object().key("points").begin_array();
  for (const auto& p : points) w.begin_array().value(p[0]).value(p[1]).value(p[2]).end_array();
  w.end_array().end_object();
  vcs::write_file_atomic(out, w.str() + "\n");
}

void write_touching(const WorkflowComparison& c, bool json) {
  JsonWriter w;
  w.begin_object().field("radius", c.touching_radius).key("touching").begin_array();
  for (size_t k = 0; k < c.workflows.size(); ++k) {
    const auto& wf = c.workflows[k];
    if (json) {
      w.begin_object().field("ref", wf.ref).key("commits").begin_array();
      for (size_t i : c.touching[k])
        w.begin_object().field("index", uint64_t(i)).field("commit", wf.commits[i].hex()).end_object();
      w.end_array().end_object();
      continue;
    }
    std::cout << wf.ref << ": " << c.touching[k].size() << " of " << wf.commits.size()
              << " commits change faces within " << core::render::legend_number(c.touching_radius) << "\n";
    for (size_t i : c.touching[k])
      std::cout << "  " << wf.ref << ":" << i << " (" << wf.commits[i].short_hex() << ")  " << wf.operations[i] << "\n";
  }
  w.end_array().end_object();
  if (json) std::cout << w.str() << "\n";
}

void write_report(const WorkflowComparison& c) {
  const auto& r = c.result;
  std::cout << c.path << ": " << c.workflows.size() << " workflows, " << r.size() << " snapshots; labels "
            << r.labels.global << " global, " << r.labels.local << " local" << (c.from_cache ? " (cached)" : "")
            << (c.matchings_reused ? "; " + std::to_string(c.matchings_reused) + " of " +
                                         std::to_string(c.matchings_reused + c.matchings_computed) +
                                         " matchings from earlier comparisons"
                                   : "")
            << "\n";
  std::cout << std::fixed << std::setprecision(4);
  const auto& ref = c.workflows[0];
  for (size_t w = 0; w < c.workflows.size(); ++w) {
    const auto& wf = c.workflows[w];
    std::cout << "\n" << wf.ref << (w == 0 ? " (reference)" : "") << ": " << wf.commits.size() << " snapshots";
    if (w == 0) {
      std::cout << "\n";
      continue;
    }
    auto d = r.closest_distances(w, 0);
    double mean = 0;
    for (double x : d) mean += x / static_cast<double>(d.size());
    std::cout << ", mean distance to " << ref.ref << "'s closest " << mean << ", finals "
              << r.at(r.first[w + 1] - 1, r.first[1] - 1) << "\n";
    for (size_t s : r.spikes(w, 0, 3))
      std::cout << "  spike at " << wf.ref << ":" << s << " (" << wf.commits[s].short_hex() << ")  " << d[s] << "  "
                << wf.operations[s] << "\n";
  }
}

}  // namespace

int cmd_compare(Args& a) {
  CLI::App app{"Compare workflows of one task (CrossComp, thesis ch. 5): branches of snapshots, as "
               "import-sequence --branch makes them; the first is the reference (the tutorial's author).",
               "compare"};
  std::vector<std::string> refs;
  std::string path_arg, closest, heatmap, embed, finals, touching;
  std::vector<std::string> at;
  ImageOptions image;
  bool json = false, no_cache = false;
  app.add_option("refs", refs, "The workflows' refs, the reference first")->required();
  app.add_option("--path", path_arg, "The mesh path (default: the reference's only mesh)");
  app.add_option("--closest", closest,
                 "REF:N: the snapshot of every other workflow closest to snapshot N of REF at the same point of "
                 "the task (cross-workflow scrubbing: it never runs back as N grows)");
  app.add_option("--touching", touching,
                 "Each workflow's commits changing faces within R of X,Y,Z or corresponding to faces there: X,Y,Z[:R]");
  app.add_option("--heatmap", heatmap, "Draw the distance matrix to OUT.png");
  app.add_option("--at", at, "With --heatmap: time cursors at REF:N[,REF:N...]")->delimiter(',');
  app.add_option("--embed", embed, "The snapshots' Isomap coordinates: OUT.json, or a picture of them, OUT.png");
  app.add_option("--finals", finals, "Draw the final meshes coloured by their correspondence to OUT.png");
  add_image_options(app, image);
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  app.add_flag("--no-cache", no_cache, "Compute again, neither reading nor writing the cached result");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  return run_command(app, a, [&] {
    auto repo = open_here();
    for (const auto* out : {&heatmap, &finals})
      if (!out->empty()) check_image_path(*out);
    if (!embed.empty()) {
      if (!ends_with(embed, ".json") && !ends_with(embed, ".png"))
        throw vcs::Error(vcs::ErrorCode::BadInput, "--embed writes OUT.json or OUT.png, not '" + embed + "'");
      if (ends_with(embed, ".png")) check_image_path(embed);
    }
    if (!at.empty() && heatmap.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "--at needs --heatmap");
    vcs::CompareOptions o;
    o.refs = refs;
    if (!path_arg.empty()) o.path = repo_paths(repo, {path_arg})[0];
    o.use_cache = !no_cache;
    if (!touching.empty()) {
      auto t = parse_touching(touching);
      o.touching = vcs::CompareOptions::Region{t.point, t.radius};
    }
    TerminalProgress progress(false, progress_choice);
    auto c = vcs::compare_workflows(repo, o, progress.get());
    std::vector<size_t> cursors;
    for (const auto& spec : at) {
      auto [w, n] = snapshot_named(c, spec, "--at");
      cursors.push_back(c.result.first[w] + n);
    }
    if (!heatmap.empty()) write_image(heatmap, vcs::heatmap_image(c, cursors));
    if (!embed.empty()) write_embedding(c, embed);
    if (!finals.empty()) write_image(finals, vcs::finals_image(repo, c, render_options(image)));
    bool pictures = !heatmap.empty() || !embed.empty() || !finals.empty();
    if (!touching.empty()) {
      write_touching(c, json);
    } else if (!closest.empty()) {
      auto [w, n] = snapshot_named(c, closest, "--closest");
      write_closest(c, w, n, json);
    } else if (json) {
      write_json(c);
    } else if (!pictures) {
      write_report(c);
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
