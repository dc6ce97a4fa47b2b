// The ASCII history graph of `log --graph`, in git's style ("* ", "| ", "|\", "|/").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"

namespace mvcs::commands {

struct GraphRow {
  std::vector<std::string> before;  // connector lines to print before the commit
  std::string prefix;               // for the commit's first line
  std::string continuation;         // for its further lines
  std::vector<std::string> after;   // connector lines to print after it
};

class LogGraph {
 public:
  // Feed commits in display order (children before parents).
  GraphRow next(const objects::ObjectId& id, const std::vector<objects::ObjectId>& parents);

 private:
  std::string lanes_line(std::optional<size_t> star) const;
  std::vector<std::optional<objects::ObjectId>> lanes_;
};

}  // namespace mvcs::commands
