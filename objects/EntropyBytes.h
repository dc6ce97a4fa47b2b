// An estimate of what zstd's entropy stage makes of a byte stream, for writers that
// choose between codings of the same data (objects/CornerCoding.h,
// objects/PositionPrediction.h). Pure; thread-safe.
#pragma once

#include <string_view>

namespace mvcs::objects {

// Bytes an order-0 entropy coder would need for `bytes`: close to what zstd's literal
// stage makes of symbol and varint streams, and cheap enough to decide a coding with.
double entropy_bytes(std::string_view bytes);

}  // namespace mvcs::objects
