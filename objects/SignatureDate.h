// How mvcs prints when a signature was made: always in the signer's own time zone (its
// tz_minutes), as git does, so a commit made at 00:13 in Berlin reads 00:13 and that
// day's date everywhere: log, show, cat-object, the blame table and the blame picture's
// legend. Pure functions; thread-safe.
#pragma once

#include <string>

#include "objects/Signature.h"

namespace mvcs::objects {

// git's default form: "Sat Dec 12 05:34:46 2026 +0000" (day not zero-padded).
std::string format_date(const Signature& s);

// The signer's calendar day, "2026-12-12" (git's --date=short).
std::string format_short_date(const Signature& s);

}  // namespace mvcs::objects
