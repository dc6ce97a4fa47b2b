// Who did something, and when.
#pragma once

#include <cstdint>
#include <string>

namespace mvcs::objects {

struct Signature {
  std::string name;
  std::string email;
  int64_t time = 0;        // seconds since the Unix epoch, UTC
  int32_t tz_minutes = 0;  // the author's offset from UTC, e.g. +60 for +0100
  bool operator==(const Signature&) const = default;
};

}  // namespace mvcs::objects
