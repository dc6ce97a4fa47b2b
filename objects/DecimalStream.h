// The state a delta-coded decimal stream carries from one value to the next
// (docs/format.md, "decimalΔ"): the last value's exponent and mantissa.
#pragma once

#include <cstdint>

namespace mvcs::objects {

struct DecimalStream {
  int64_t exponent = 0, mantissa = 0;
};

}  // namespace mvcs::objects
