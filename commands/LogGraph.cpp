#include "commands/LogGraph.h"

namespace mvcs::commands {
using objects::ObjectId;

std::string LogGraph::lanes_line(std::optional<size_t> star) const {
  std::string s;
  for (size_t i = 0; i < lanes_.size(); ++i) s += (star && *star == i) ? "* " : lanes_[i] ? "| " : "  ";
  return s;
}

GraphRow LogGraph::next(const ObjectId& id, const std::vector<ObjectId>& parents) {
  GraphRow row;
  std::optional<size_t> col;
  for (size_t i = 0; i < lanes_.size(); ++i) {
    if (lanes_[i] != id) continue;
    if (!col) {
      col = i;
      continue;
    }
    // A second lane waited for this commit: it joins the first here ("|/").
    std::string s = lanes_line(std::nullopt);
    s[2 * i] = ' ';
    s[2 * i - 1] = '/';
    row.before.push_back(s);
    lanes_[i].reset();
  }
  while (!lanes_.empty() && !lanes_.back()) lanes_.pop_back();
  if (!col) {
    col = lanes_.size();
    lanes_.push_back(id);
  }
  row.prefix = lanes_line(col);
  // The first parent continues the commit's lane; further parents open lanes beside it.
  lanes_[*col] = parents.empty() ? std::nullopt : std::optional(parents[0]);
  size_t opened = 0;
  for (size_t p = 1; p < parents.size(); ++p) {
    bool known = false;
    for (const auto& l : lanes_) known |= l == parents[p];
    if (known) continue;
    lanes_.insert(lanes_.begin() + long(*col + 1 + opened), parents[p]);
    ++opened;
  }
  std::string cont;
  for (size_t i = 0; i < lanes_.size(); ++i) {
    bool fresh = i > *col && i <= *col + opened;
    cont += fresh ? "  " : lanes_[i] ? "| " : "  ";
  }
  row.continuation = cont;
  if (opened) {
    // As git: the merge's row is as wide as the one that opens its lanes ("*   ").
    row.prefix.insert(2 * *col + 2, std::string(2 * opened, ' '));
    // git draws the opening edge between the two columns, not in the new one.
    std::string s = cont;
    for (size_t i = *col + 1; i <= *col + opened; ++i) s[2 * i - 1] = '\\';
    row.after.push_back(s);
  }
  while (!lanes_.empty() && !lanes_.back()) lanes_.pop_back();
  return row;
}

}  // namespace mvcs::commands
