#include "commands/Identity.h"

#include <cstdlib>
#include <ctime>

#include "vcs/base/Error.h"

namespace mvcs::commands {

std::string global_config_path() {
  if (const char* p = std::getenv("MVCS_CONFIG_GLOBAL")) return p;
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.mvcsconfig";
}

vcs::Config global_config() { return vcs::Config::load(global_config_path()); }

namespace {

bool parse_zone(std::string_view z, int32_t& minutes) {
  if (z == "Z" || z == "z") { minutes = 0; return true; }
  if (z.size() < 5 || (z[0] != '+' && z[0] != '-')) return false;
  std::string digits;
  for (char c : z.substr(1))
    if (c != ':') digits += c;
  if (digits.size() != 4 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  int m = std::stoi(digits.substr(0, 2)) * 60 + std::stoi(digits.substr(2));
  minutes = z[0] == '-' ? -m : m;
  return m <= 24 * 60;
}

}  // namespace

objects::Signature with_date(objects::Signature s, const std::string& date) {
  auto bad = [&] { return vcs::Error(vcs::ErrorCode::BadInput, "invalid date '" + date + "'"); };
  std::string d = date;
  if (!d.empty() && d[0] == '@') d = d.substr(1);
  size_t space = d.find(' ');
  std::string first = d.substr(0, space);
  if (!first.empty() && first.find_first_not_of("0123456789") == std::string::npos) {
    s.time = std::stoll(first);
    s.tz_minutes = 0;
    if (space != std::string::npos && !parse_zone(d.substr(space + 1), s.tz_minutes)) throw bad();
    return s;
  }
  std::tm tm{};
  const char* rest = strptime(d.c_str(), "%Y-%m-%dT%H:%M:%S", &tm);
  if (!rest) rest = strptime(d.c_str(), "%Y-%m-%d %H:%M:%S", &tm);
  if (!rest) throw bad();
  int32_t zone = 0;
  if (*rest && !parse_zone(rest, zone)) throw bad();
  s.time = int64_t(timegm(&tm)) - int64_t(zone) * 60;
  s.tz_minutes = zone;
  return s;
}

namespace {

objects::Signature identity_from(const vcs::Config* repo_config, bool required) {
  objects::Signature s;
  vcs::Config global = global_config();
  auto pick = [&](const char* env, const char* key) -> std::optional<std::string> {
    if (const char* v = std::getenv(env); v && *v) return std::string(v);
    if (repo_config)
      if (auto v = repo_config->get(key)) return v;
    return global.get(key);
  };
  auto name = pick("MVCS_AUTHOR_NAME", "user.name");
  auto email = pick("MVCS_AUTHOR_EMAIL", "user.email");
  if ((!name || !email) && !required) name = email = "";
  if (!name || !email)
    throw vcs::Error(vcs::ErrorCode::BadInput,
                     "author identity unknown\n\n  mvcs config --global user.name \"Your Name\"\n"
                     "  mvcs config --global user.email \"you@example.com\"\n\nto set your identity");
  s.name = *name;
  s.email = *email;
  if (const char* date = std::getenv("MVCS_AUTHOR_DATE"); date && *date) return with_date(s, date);
  s.time = int64_t(std::time(nullptr));
  std::tm local{};
  time_t now = time_t(s.time);
  localtime_r(&now, &local);
  s.tz_minutes = int32_t(local.tm_gmtoff / 60);
  return s;
}

}  // namespace

objects::Signature current_identity(vcs::Repository& repo) { return identity_from(&repo.config(), true); }

objects::Signature reflog_identity(const vcs::Config* repo_config) {
  try {
    return identity_from(repo_config, false);
  } catch (const vcs::Error& e) {
    if (e.code() != vcs::ErrorCode::BadInput) throw;
    objects::Signature s;  // a bad date or config must not stop commands that only read
    s.time = int64_t(std::time(nullptr));
    return s;
  }
}

objects::Signature identity_if_known(vcs::Repository& repo) {
  try {
    return current_identity(repo);
  } catch (const vcs::Error& e) {
    if (e.code() != vcs::ErrorCode::BadInput) throw;
    return {};
  }
}

}  // namespace mvcs::commands
