// A minimal streaming JSON writer for --json output (forms documented in docs/json.md).
//
// The output is always valid JSON in UTF-8: a string's bytes that are not UTF-8 (a
// Latin-1 file name, say) are written as U+FFFD. Paths keep their bytes another way:
// path_field() adds KEY_hex with the raw bytes when a path is not UTF-8.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mvcs::commands {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(int64_t v);
  JsonWriter& value(uint64_t v);
  JsonWriter& value(int v) { return value(int64_t(v)); }
  JsonWriter& value(double v);  // shortest round-trip; non-finite as null
  JsonWriter& value(bool v);
  JsonWriter& null();
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }
  // "k":"path" and, when the path's bytes are not UTF-8, "k_hex":"<their lowercase hex>".
  JsonWriter& path_field(std::string_view k, std::string_view path);

  // Whether `s` is valid UTF-8 (what value() writes unchanged).
  static bool is_utf8(std::string_view s);
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool after_key_ = false;
};

}  // namespace mvcs::commands
