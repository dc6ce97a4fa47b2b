// A small strict JSON parser for the end-to-end tests: enough to check the shapes of
// `mvcs ... --json` output (docs/json.md) without a third-party dependency.
//
//   mvcs::test::Json v = mvcs::test::Json::parse(text);   // throws std::runtime_error
//   v.is_object(), v["key"], v.at(3), v.size(), v.str(), v.num(), v.has("key")
#pragma once

#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mvcs::test {

class Json {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };

  Json() = default;

  static Json parse(std::string_view text) {
    Parser p{text, 0};
    p.ws();
    Json v = p.value(0);
    p.ws();
    if (p.i != text.size()) p.fail("trailing characters after the JSON value");
    return v;
  }

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::Null; }
  bool is_bool() const { return type_ == Type::Bool; }
  bool is_number() const { return type_ == Type::Number; }
  bool is_string() const { return type_ == Type::String; }
  bool is_array() const { return type_ == Type::Array; }
  bool is_object() const { return type_ == Type::Object; }

  bool boolean() const { expect(Type::Bool); return bool_; }
  double num() const { expect(Type::Number); return std::strtod(text_.c_str(), nullptr); }
  // The number as written (e.g. to compare integers exactly).
  const std::string& raw_number() const { expect(Type::Number); return text_; }
  const std::string& str() const { expect(Type::String); return text_; }

  size_t size() const {
    if (type_ == Type::Array) return items_.size();
    if (type_ == Type::Object) return members_.size();
    throw std::runtime_error("json: size() of a scalar");
  }
  const Json& at(size_t i) const {
    expect(Type::Array);
    if (i >= items_.size()) throw std::runtime_error("json: index out of range");
    return items_[i];
  }
  const std::vector<Json>& items() const { expect(Type::Array); return items_; }
  bool has(const std::string& key) const {
    expect(Type::Object);
    for (const auto& [k, v] : members_)
      if (k == key) return true;
    return false;
  }
  const Json& operator[](const std::string& key) const {
    expect(Type::Object);
    for (const auto& [k, v] : members_)
      if (k == key) return v;
    throw std::runtime_error("json: no key '" + key + "'");
  }
  const std::vector<std::pair<std::string, Json>>& members() const { expect(Type::Object); return members_; }
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : members()) out.push_back(k);
    return out;
  }

 private:
  void expect(Type t) const {
    static const char* names[] = {"null", "bool", "number", "string", "array", "object"};
    if (type_ != t)
      throw std::runtime_error(std::string("json: expected ") + names[int(t)] + ", have " + names[int(type_)]);
  }

  struct Parser {
    std::string_view s;
    size_t i;

    [[noreturn]] void fail(const std::string& what) const {
      throw std::runtime_error("json: " + what + " at offset " + std::to_string(i));
    }
    void ws() {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t')) ++i;
    }
    bool eat(char c) {
      if (i < s.size() && s[i] == c) {
        ++i;
        return true;
      }
      return false;
    }
    void literal(std::string_view word) {
      if (s.substr(i, word.size()) != word) fail("bad literal");
      i += word.size();
    }
    Json value(int depth) {
      if (depth > 200) fail("nesting too deep");
      if (i >= s.size()) fail("unexpected end");
      Json v;
      char c = s[i];
      if (c == '{') {
        ++i;
        v.type_ = Type::Object;
        ws();
        if (eat('}')) return v;
        for (;;) {
          ws();
          if (i >= s.size() || s[i] != '"') fail("expected a key");
          std::string k = string();
          ws();
          if (!eat(':')) fail("expected ':'");
          ws();
          v.members_.emplace_back(std::move(k), value(depth + 1));
          ws();
          if (eat('}')) return v;
          if (!eat(',')) fail("expected ',' or '}'");
        }
      }
      if (c == '[') {
        ++i;
        v.type_ = Type::Array;
        ws();
        if (eat(']')) return v;
        for (;;) {
          ws();
          v.items_.push_back(value(depth + 1));
          ws();
          if (eat(']')) return v;
          if (!eat(',')) fail("expected ',' or ']'");
        }
      }
      if (c == '"') {
        v.type_ = Type::String;
        v.text_ = string();
        return v;
      }
      if (c == 't') { literal("true"); v.type_ = Type::Bool; v.bool_ = true; return v; }
      if (c == 'f') { literal("false"); v.type_ = Type::Bool; v.bool_ = false; return v; }
      if (c == 'n') { literal("null"); return v; }
      if (c == '-' || (c >= '0' && c <= '9')) {
        size_t start = i;
        eat('-');
        if (i >= s.size() || !(s[i] >= '0' && s[i] <= '9')) fail("bad number");
        if (s[i] == '0') ++i;
        else while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        if (eat('.')) {
          if (i >= s.size() || !(s[i] >= '0' && s[i] <= '9')) fail("bad fraction");
          while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        }
        if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
          ++i;
          if (!eat('+')) eat('-');
          if (i >= s.size() || !(s[i] >= '0' && s[i] <= '9')) fail("bad exponent");
          while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        }
        v.type_ = Type::Number;
        v.text_ = std::string(s.substr(start, i - start));
        return v;
      }
      fail(std::string("unexpected character '") + c + "'");
    }
    static void utf8(std::string& out, uint32_t cp) {
      if (cp < 0x80) {
        out += char(cp);
      } else if (cp < 0x800) {
        out += char(0xC0 | (cp >> 6));
        out += char(0x80 | (cp & 0x3F));
      } else if (cp < 0x10000) {
        out += char(0xE0 | (cp >> 12));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
      } else {
        out += char(0xF0 | (cp >> 18));
        out += char(0x80 | ((cp >> 12) & 0x3F));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
      }
    }
    uint32_t hex4() {
      if (i + 4 > s.size()) fail("short \\u escape");
      uint32_t v = 0;
      for (int k = 0; k < 4; ++k) {
        char c = s[i++];
        v <<= 4;
        if (c >= '0' && c <= '9') v |= uint32_t(c - '0');
        else if (c >= 'a' && c <= 'f') v |= uint32_t(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F') v |= uint32_t(c - 'A' + 10);
        else fail("bad \\u escape");
      }
      return v;
    }
    std::string string() {
      ++i;  // opening quote
      std::string out;
      for (;;) {
        if (i >= s.size()) fail("unterminated string");
        unsigned char c = static_cast<unsigned char>(s[i++]);
        if (c == '"') return out;
        if (c < 0x20) fail("control character in a string");
        if (c != '\\') {
          out += char(c);
          continue;
        }
        if (i >= s.size()) fail("unterminated escape");
        char e = s[i++];
        switch (e) {
          case '"': out += '"'; break;
          case '\\': out += '\\'; break;
          case '/': out += '/'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'n': out += '\n'; break;
          case 'r': out += '\r'; break;
          case 't': out += '\t'; break;
          case 'u': {
            uint32_t cp = hex4();
            if (cp >= 0xD800 && cp < 0xDC00 && s.substr(i, 2) == "\\u") {
              i += 2;
              uint32_t lo = hex4();
              cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            }
            utf8(out, cp);
            break;
          }
          default: fail("bad escape");
        }
      }
    }
  };

  Type type_ = Type::Null;
  bool bool_ = false;
  std::string text_;  // string value, or a number's text
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace mvcs::test
