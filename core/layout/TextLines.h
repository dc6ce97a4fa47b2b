// Physical lines of a text mesh file, for layout extraction: each line's exact bytes
// (end of line included) and its text (without '\n' and trailing '\r's, as
// core/TextScanner reads it).
#pragma once

#include <cstring>
#include <string>
#include <string_view>

namespace mvcs::core::layout {

struct TextLine {
  std::string_view bytes;  // the line as stored, "\n" or "\r\n" included
  std::string_view text;   // without its end of line
};

class TextLines {
 public:
  explicit TextLines(std::string_view data) : data_(data) {}
  bool next(TextLine& line) {
    if (pos_ >= data_.size()) return false;
    const char* b = data_.data() + pos_;
    const void* nl = std::memchr(b, '\n', data_.size() - pos_);
    size_t end = nl ? size_t(static_cast<const char*>(nl) - data_.data()) + 1 : data_.size();
    size_t text_end = nl ? end - 1 : end;
    while (text_end > pos_ && data_[text_end - 1] == '\r') --text_end;
    line.bytes = data_.substr(pos_, end - pos_);
    line.text = data_.substr(pos_, text_end - pos_);
    pos_ = end;
    return true;
  }
  size_t offset() const { return pos_; }

 private:
  std::string_view data_;
  size_t pos_ = 0;
};

// The end of line of the first line: "\r\n" or "\n" (also for files without one).
inline std::string detect_eol(std::string_view data) {
  size_t nl = data.find('\n');
  return nl != data.npos && nl > 0 && data[nl - 1] == '\r' ? "\r\n" : "\n";
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The first blank-separated word of `text` and what follows it.
inline std::string_view first_word(std::string_view text, std::string_view* rest = nullptr) {
  size_t b = 0;
  while (b < text.size() && is_blank(text[b])) ++b;
  size_t e = b;
  while (e < text.size() && !is_blank(text[e])) ++e;
  if (rest) *rest = text.substr(e);
  return text.substr(b, e - b);
}

}  // namespace mvcs::core::layout
