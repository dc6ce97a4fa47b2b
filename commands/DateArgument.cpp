#include "commands/DateArgument.h"

#include <ctime>
#include <sstream>
#include <vector>

#include "commands/Identity.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

namespace {

int64_t unit_seconds(std::string unit) {
  if (unit.size() > 1 && unit.back() == 's') unit.pop_back();
  if (unit == "second" || unit == "sec") return 1;
  if (unit == "minute" || unit == "min") return 60;
  if (unit == "hour") return 3600;
  if (unit == "day") return 86400;
  if (unit == "week") return 7 * 86400;
  if (unit == "month") return 30 * 86400;
  if (unit == "year") return 365 * 86400;
  return 0;
}

// "N units [ago]" as words; false when `words` is not that.
bool relative(const std::vector<std::string>& words, int64_t now, int64_t& out) {
  if (words.size() < 2 || words.size() > 3 || (words.size() == 3 && words[2] != "ago")) return false;
  if (words[0].empty() || words[0].find_first_not_of("0123456789") != std::string::npos || words[0].size() > 9)
    return false;
  int64_t unit = unit_seconds(words[1]);
  if (!unit) return false;
  out = now - std::stoll(words[0]) * unit;
  return true;
}

}  // namespace

int64_t parse_date_argument(const std::string& text, int64_t now) {
  if (text == "now") return now;
  if (text == "yesterday") return now - 86400;
  std::vector<std::string> words;
  std::string spaced = text;
  for (char& c : spaced)
    if (c == '.') c = ' ';
  std::istringstream in(spaced);
  for (std::string w; in >> w;) words.push_back(w);
  int64_t out = 0;
  if (relative(words, now, out)) return out;
  std::tm day{};
  if (const char* rest = strptime(text.c_str(), "%Y-%m-%d", &day); rest && !*rest) {
    day.tm_isdst = -1;
    return int64_t(std::mktime(&day));
  }
  try {
    return with_date(objects::Signature{}, text).time;
  } catch (const vcs::Error&) {
    throw vcs::Error(vcs::ErrorCode::BadInput, "cannot read the date '" + text +
                                                   "' (try \"2026-12-12\", \"2026-12-12 10:00:00\", \"@1700000000\" "
                                                   "or \"2 weeks ago\")");
  }
}

}  // namespace mvcs::commands
