// `mvcs log --summarize[=N]` and `mvcs log --touching X,Y,Z[:R]` (issue 6): the history
// of one mesh path as 3DFlow steps, or only the commits (or steps) that change faces
// near a point.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>

#include "objects/ObjectId.h"

#include "vcs/repo/Repository.h"

namespace mvcs::commands {

inline constexpr size_t kDefaultSummarySteps = 8;

// The region of --touching X,Y,Z[:R] (log and compare); Error(BadInput) for anything else.
struct Touch {
  std::array<double, 3> point{};
  std::optional<double> radius;
};
Touch parse_touching(const std::string& text);

// The N of --summarize[=N]: kDefaultSummarySteps for "", else a count of at least 1
// (Error(BadInput) otherwise).
size_t summary_steps(const std::string& text);

// `path` "" means the revision's only mesh. `touching` "" means every step. Returns the
// exit code.
int summarized_log(vcs::Repository& repo, const std::string& revision, const std::string& path, size_t steps,
                   const std::string& touching, bool quiet);

// The commits of the path's first-parent history that change faces near the point of
// `touching` (X,Y,Z[:R]), for the plain log to show in its formats. `path` as above.
std::set<objects::ObjectId> touching_commits(vcs::Repository& repo, const std::string& revision,
                                             const std::string& path, const std::string& touching);

}  // namespace mvcs::commands
