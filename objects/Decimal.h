// The decimal form of a double (docs/format.md, "decimal"): the pair that the `decimal`
// and `decimalΔ` primitives and predicted positions (objects/PositionPrediction.h) store.
// Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <optional>

namespace mvcs::objects {

// x = mantissa × 10^exponent with the digits of x's shortest round-trip form (to_chars),
// or false for values without one (NaN, ±Inf, −0.0). Any decimal of the same value, such
// as mantissa × 10^k × 10^(exponent − k), reads back to x too.
bool split_decimal(double x, int64_t& mantissa, int64_t& exponent);

// The double nearest mantissa × 10^exponent, exactly as std::from_chars reads
// "{mantissa}e{exponent}"; nullopt for an exponent beyond ±400 or a value beyond a
// double's range.
std::optional<double> compose_decimal(int64_t mantissa, int64_t exponent);

}  // namespace mvcs::objects
