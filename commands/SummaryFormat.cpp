#include "commands/SummaryFormat.h"

#include <algorithm>
#include <cstdio>

namespace mvcs::commands {

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string point(const std::array<double, 3>& p) {
  return "(" + num(p[0]) + ", " + num(p[1]) + ", " + num(p[2]) + ")";
}

}  // namespace

void print_summary(std::ostream& out, const vcs::PathSummary& s, const std::vector<std::vector<uint32_t>>& steps) {
  out << s.path << ": " << s.commits.size() << (s.commits.size() == 1 ? " commit" : " commits") << " in "
      << steps.size() << (steps.size() == 1 ? " step" : " steps") << "\n";
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto& step = steps[k];
    auto st = s.stats(step);
    out << "\nstep " << (k + 1) << "/" << steps.size() << " (" << step.size()
        << (step.size() == 1 ? " commit" : " commits") << ")\n";
    for (uint32_t i : step) out << "    " << s.commits[i].short_hex() << "  " << s.subjects[i] << "\n";
    out << "    +" << st.faces_added << " faces  -" << st.faces_deleted << " faces  area +" << num(st.area_added)
        << " -" << num(st.area_deleted) << " (net " << (st.area_added >= st.area_deleted ? "+" : "")
        << num(st.area_added - st.area_deleted) << ")";
    if (st.box.empty()) out << "  region: none\n";
    else out << "  region " << point(st.box.lo) << " to " << point(st.box.hi) << "\n";
  }
}

std::vector<size_t> clamp_levels(const std::vector<size_t>& asked, size_t commits) {
  std::vector<size_t> out;
  for (size_t n : asked) out.push_back(std::clamp<size_t>(n, 1, std::max<size_t>(commits, 1)));
  return out;
}

void write_summary_json(JsonWriter& w, const vcs::PathSummary& s, const std::vector<size_t>& levels) {
  w.begin_object().path_field("path", s.path).key("commits").begin_array();
  for (const auto& c : s.commits) w.value(c.hex());
  w.end_array().key("levels").begin_array();
  for (size_t n : levels) {
    auto steps = s.level(n);
    w.begin_object().field("n", uint64_t(steps.size())).key("steps").begin_array();
    for (const auto& step : steps) {
      auto st = s.stats(step);
      w.begin_object().key("commits").begin_array();
      for (uint32_t i : step) w.value(uint64_t(i));
      w.end_array();
      w.field("faces_added", uint64_t(st.faces_added)).field("faces_deleted", uint64_t(st.faces_deleted));
      w.field("area_added", st.area_added).field("area_deleted", st.area_deleted);
      w.key("bbox");
      if (st.box.empty()) {
        w.null();
      } else {
        w.begin_array().begin_array();
        for (double v : st.box.lo) w.value(v);
        w.end_array().begin_array();
        for (double v : st.box.hi) w.value(v);
        w.end_array().end_array();
      }
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array().end_object();
}

}  // namespace mvcs::commands
