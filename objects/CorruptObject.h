// Raised when stored bytes do not decode as the object kind they claim to be.
#pragma once

#include <stdexcept>
#include <string>

namespace mvcs::objects {

class CorruptObject : public std::runtime_error {
 public:
  explicit CorruptObject(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace mvcs::objects
