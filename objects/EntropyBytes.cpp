#include "objects/EntropyBytes.h"

#include <array>
#include <cmath>

namespace mvcs::objects {

double entropy_bytes(std::string_view bytes) {
  std::array<double, 256> count{};
  for (unsigned char c : bytes) ++count[c];
  double bits = 0;
  for (double n : count)
    if (n > 0) bits -= n * std::log2(n / double(bytes.size()));
  return bits / 8;
}

}  // namespace mvcs::objects
