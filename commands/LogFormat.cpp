#include "commands/LogFormat.h"

#include <sstream>

#include "objects/SignatureDate.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

namespace {

std::string plural(int64_t n, const char* unit) {
  return std::to_string(n) + " " + unit + (n == 1 ? "" : "s");
}

std::string subject(const std::string& message) { return message.substr(0, message.find('\n')); }

std::string body(const std::string& message) {
  size_t blank = message.find("\n\n");
  return blank == std::string::npos ? "" : message.substr(blank + 2);
}

std::string parents(const objects::Commit& c, bool full) {
  std::string s;
  for (const auto& p : c.parents) s += (s.empty() ? "" : " ") + (full ? p.hex() : p.short_hex(7));
  return s;
}

// The placeholder at format[i] (after '%'): its text, and how many characters it took (0: none).
size_t expand_one(const std::string& f, size_t i, const vcs::LogEntry& e, const Decorations& d, int64_t now,
                  std::string& out) {
  const auto& c = e.commit;
  char a = f[i], b = i + 1 < f.size() ? f[i + 1] : '\0';
  switch (a) {
    case '%': out += '%'; return 1;
    case 'n': out += '\n'; return 1;
    case 'H': out += e.id.hex(); return 1;
    case 'h': out += e.id.short_hex(7); return 1;
    case 'T': out += c.tree.hex(); return 1;
    case 't': out += c.tree.short_hex(7); return 1;
    case 'P': out += parents(c, true); return 1;
    case 'p': out += parents(c, false); return 1;
    case 's': out += subject(c.message); return 1;
    case 'b': out += body(c.message); return 1;
    case 'B': out += c.message; return 1;
    case 'd': out += decoration(d, e.id); return 1;
    case 'D': {
      std::string s = decoration(d, e.id);
      out += s.empty() ? s : s.substr(2, s.size() - 3);
      return 1;
    }
    case 'a':
    case 'c': {
      const objects::Signature& s = a == 'a' ? c.author : c.committer;
      switch (b) {
        case 'n': out += s.name; return 2;
        case 'e': out += s.email; return 2;
        case 'd': out += objects::format_date(s); return 2;
        case 'r': out += relative_date(s.time, now); return 2;
        case 't': out += std::to_string(s.time); return 2;
        default: return 0;
      }
    }
    default: return 0;
  }
}

}  // namespace

LogFormat parse_pretty(const std::string& value) {
  LogFormat f;
  if (value == "medium" || value.empty()) return f;
  if (value == "short") f.style = LogFormat::Style::Short;
  else if (value == "full") f.style = LogFormat::Style::Full;
  else if (value == "oneline") f.style = LogFormat::Style::Oneline;
  else if (value.rfind("format:", 0) == 0) f = {LogFormat::Style::Custom, value.substr(7), false};
  else if (value.rfind("tformat:", 0) == 0) f = {LogFormat::Style::Custom, value.substr(8), true};
  else if (value.find('%') != std::string::npos) f = {LogFormat::Style::Custom, value, true};
  else
    throw vcs::Error(vcs::ErrorCode::BadInput, "invalid --pretty format: " + value +
                                                   " (oneline, short, medium, full, format:..., tformat:...)");
  return f;
}

std::string relative_date(int64_t then, int64_t now) {
  if (then > now) return "in the future";
  int64_t diff = now - then;
  if (diff < 90) return plural(diff, "second") + " ago";
  diff = (diff + 30) / 60;
  if (diff < 90) return plural(diff, "minute") + " ago";
  diff = (diff + 30) / 60;
  if (diff < 36) return plural(diff, "hour") + " ago";
  diff = (diff + 12) / 24;  // days
  if (diff < 14) return plural(diff, "day") + " ago";
  if (diff < 70) return plural((diff + 3) / 7, "week") + " ago";
  if (diff < 365) return plural((diff + 15) / 30, "month") + " ago";
  if (diff < 1825) {
    int64_t total_months = (diff * 12 * 2 + 365) / (365 * 2);
    int64_t years = total_months / 12, months = total_months % 12;
    if (months) return plural(years, "year") + ", " + plural(months, "month") + " ago";
    return plural(years, "year") + " ago";
  }
  return plural((diff + 183) / 365, "year") + " ago";
}

std::string expand_format(const std::string& f, const vcs::LogEntry& e, const Decorations& d, int64_t now) {
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '%' || i + 1 >= f.size()) {
      out += f[i];
      continue;
    }
    size_t used = expand_one(f, i + 1, e, d, now, out);
    if (used) i += used;
    else out += '%';
  }
  return out;
}

void print_entry(std::ostream& out, const vcs::LogEntry& e, const Decorations& d, const LogFormat& f, int64_t now,
                 const std::string& first_prefix, const std::string& prefix) {
  using Style = LogFormat::Style;
  switch (f.style) {
    case Style::Medium: print_commit(out, e, d, first_prefix, prefix, false); return;
    case Style::Oneline: print_oneline(out, e, d, first_prefix); return;
    case Style::Custom: {
      out << first_prefix;
      for (char ch : expand_format(f.format, e, d, now)) {
        out << ch;
        if (ch == '\n') out << prefix;
      }
      if (f.terminator) out << "\n";
      return;
    }
    case Style::Short:
    case Style::Full: break;
  }
  const auto& c = e.commit;
  out << first_prefix << "commit " << e.id.hex() << decoration(d, e.id) << "\n";
  if (c.parents.size() > 1) out << prefix << "Merge: " << parents(c, false) << "\n";
  out << prefix << "Author: " << c.author.name << " <" << c.author.email << ">\n";
  if (f.style == Style::Full) out << prefix << "Commit: " << c.committer.name << " <" << c.committer.email << ">\n";
  out << prefix << "\n";
  if (f.style == Style::Short) {
    out << prefix << "    " << subject(c.message) << "\n";
    return;
  }
  std::istringstream msg(c.message);
  for (std::string line; std::getline(msg, line);) out << prefix << "    " << line << "\n";
}

}  // namespace mvcs::commands
