#include "commands/SummaryLog.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include "commands/CommandRunner.h"
#include "commands/SummaryFormat.h"
#include "vcs/base/Error.h"
#include "vcs/history/PathSummary.h"

namespace mvcs::commands {

Touch parse_touching(const std::string& text) {
  Touch t;
  std::string pt = text, r;
  if (auto colon = text.find(':'); colon != std::string::npos) {
    pt = text.substr(0, colon);
    r = text.substr(colon + 1);
  }
  auto bad = [&] { return vcs::Error(vcs::ErrorCode::BadInput, "--touching wants X,Y,Z[:R], not '" + text + "'"); };
  auto number = [&](const std::string& s) {
    size_t used = 0;
    double v;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      throw bad();
    }
    if (used != s.size() || !std::isfinite(v)) throw bad();
    return v;
  };
  std::stringstream in(pt);
  std::string part;
  int k = 0;
  while (std::getline(in, part, ',')) {
    if (k == 3) throw bad();
    t.point[size_t(k++)] = number(part);
  }
  if (k != 3) throw bad();
  if (!r.empty()) {
    t.radius = number(r);
    if (*t.radius < 0) throw bad();
  }
  return t;
}

size_t summary_steps(const std::string& text) {
  if (text.empty()) return kDefaultSummarySteps;
  size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v == 0 || text[0] == '-')
    throw vcs::Error(vcs::ErrorCode::BadInput, "--summarize wants a step count of at least 1, not '" + text + "'");
  return size_t(v);
}

int summarized_log(vcs::Repository& repo, const std::string& revision, const std::string& path_in, size_t steps,
                   const std::string& touching, bool quiet) {
  std::string path = path_in.empty() ? vcs::only_mesh_path(repo, revision) : path_in;
  std::optional<Touch> touch;
  if (!touching.empty()) touch = parse_touching(touching);
  if (steps == 0) throw vcs::Error(vcs::ErrorCode::BadInput, "--summarize wants at least 1 step");
  vcs::PathSummary s = vcs::summarize_path(repo, path, revision);
  double radius = touch ? touch->radius.value_or(s.default_radius()) : 0;
  const std::vector<uint32_t> near = touch ? s.faces_near(touch->point, radius) : std::vector<uint32_t>{};
  std::vector<std::vector<uint32_t>> shown;
  auto all = s.level(steps);
  const size_t level_steps = all.size();
  for (auto& step : all)
    if (!touch || s.touches(step, near)) shown.push_back(std::move(step));
  if (quiet) return kOk;
  if (touch)
    std::cout << "the " << shown.size() << " of " << level_steps << " steps that change faces within " << radius
              << " of (" << touch->point[0] << ", " << touch->point[1] << ", " << touch->point[2] << "):\n";
  print_summary(std::cout, s, shown);
  return kOk;
}

std::set<objects::ObjectId> touching_commits(vcs::Repository& repo, const std::string& revision,
                                             const std::string& path_in, const std::string& touching) {
  std::string path = path_in.empty() ? vcs::only_mesh_path(repo, revision) : path_in;
  Touch touch = parse_touching(touching);
  vcs::PathSummary s = vcs::path_deltas(repo, path, revision);
  const std::vector<uint32_t> near = s.faces_near(touch.point, touch.radius.value_or(s.default_radius()));
  std::set<objects::ObjectId> out;
  for (uint32_t i = 0; i < s.commits.size(); ++i)
    if (s.touches({i}, near)) out.insert(s.commits[i]);
  return out;
}

}  // namespace mvcs::commands
