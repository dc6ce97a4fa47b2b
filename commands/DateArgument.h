// The dates `log --since/--until` take, as git's approxidate reads the common ones:
// "@1700000000", ISO 8601 ("2026-12-12T05:34:46Z", "2026-12-12 05:34:46 +0100"), a bare
// day "2026-12-12" (its local midnight), "now", "yesterday", and "N units ago" with
// seconds, minutes, hours, days, weeks, months (30 days) or years (365 days), the words
// joined by spaces or dots ("2.weeks.ago"). Pure; `now` is the caller's clock.
#pragma once

#include <cstdint>
#include <string>

namespace mvcs::commands {

// Unix seconds. Raises vcs::Error(BadInput) naming `text` when it is none of the above.
int64_t parse_date_argument(const std::string& text, int64_t now);

}  // namespace mvcs::commands
