#include "objects/SignatureDate.h"

#include <cstdio>
#include <ctime>

namespace mvcs::objects {

namespace {

// strftime of the signer's wall-clock time: the instant shifted by its zone, read as UTC.
std::string signer_time(const Signature& s, const char* format) {
  std::time_t shifted = std::time_t(s.time + int64_t(s.tz_minutes) * 60);
  std::tm tm{};
  gmtime_r(&shifted, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

}  // namespace

std::string format_date(const Signature& s) {
  std::string out = signer_time(s, "%a %b %e %H:%M:%S %Y");
  // git prints the day without padding ("Dec 2"), strftime's %e pads it.
  if (size_t pos = out.find("  "); pos != std::string::npos) out.erase(pos, 1);
  int m = s.tz_minutes < 0 ? -s.tz_minutes : s.tz_minutes;
  char zone[16];
  std::snprintf(zone, sizeof zone, "%c%02d%02d", s.tz_minutes < 0 ? '-' : '+', m / 60, m % 60);
  return out + " " + zone;
}

std::string format_short_date(const Signature& s) { return signer_time(s, "%Y-%m-%d"); }

}  // namespace mvcs::objects
