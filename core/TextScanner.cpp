#include "core/TextScanner.h"

#include <algorithm>
#include <cstring>

namespace mvcs::core {

TextScanner::TextScanner(std::string_view text, const std::string& name)
    : begin_(text.data()), pos_(text.data()), end_(text.data() + text.size()), name_(name) {
  if (text.size() >= 3 && std::memcmp(text.data(), "\xEF\xBB\xBF", 3) == 0) pos_ += 3;
}

void TextScanner::reject_nul() const {
  const void* nul = std::memchr(pos_, 0, size_t(end_ - pos_));
  if (!nul) return;
  const char* at = static_cast<const char*>(nul);
  size_t line = pos_line_ + size_t(std::count(pos_, at, '\n'));
  fail_at(line, nul_message(size_t(at - begin_)));
}

std::string TextScanner::nul_message(size_t offset) {
  return "NUL byte in a text file (byte offset " + std::to_string(offset) + ")";
}

bool TextScanner::next_line(std::string_view& line) {
  if (pos_ == end_) return false;
  const char* nl = static_cast<const char*>(std::memchr(pos_, '\n', size_t(end_ - pos_)));
  const char* stop = nl ? nl : end_;
  const char* e = stop;
  while (e != pos_ && e[-1] == '\r') --e;
  line = std::string_view(pos_, size_t(e - pos_));
  line_ = pos_line_;
  if (nl) {
    pos_ = nl + 1;
    ++pos_line_;
  } else {
    pos_ = end_;
  }
  return true;
}

std::string_view TextScanner::join_continued(std::string_view line) {
  if (line.empty() || line.back() != '\\') return line;
  size_t first_line = line_;
  joined_.assign(line.data(), line.size() - 1);
  joined_ += ' ';
  std::string_view next;
  while (next_line(next)) {
    if (!next.empty() && next.back() == '\\') {
      joined_.append(next.data(), next.size() - 1);
      joined_ += ' ';
    } else {
      joined_.append(next);
      break;
    }
  }
  line_ = first_line;
  return joined_;
}

bool TextScanner::skip_to_token(bool cross_lines) {
  for (;;) {
    while (pos_ != end_ && is_blank(*pos_)) ++pos_;
    if (pos_ == end_) return false;
    char c = *pos_;
    if (c == '\n') {
      if (!cross_lines) return false;
      ++pos_;
      ++pos_line_;
      continue;
    }
    if (c == '#' && comments_) {
      const char* nl = static_cast<const char*>(std::memchr(pos_, '\n', size_t(end_ - pos_)));
      const char* e = nl ? nl : end_;
      const char* t = e;
      while (t != pos_ && t[-1] == '\r') --t;
      comments_->emplace_back(pos_ + 1, t);
      pos_ = e;  // the '\n' itself is left for the next round
      continue;
    }
    return true;
  }
}

bool TextScanner::next_token(std::string_view& token) {
  if (!skip_to_token(true)) return false;
  const char* s = pos_;
  while (pos_ != end_ && !is_blank(*pos_) && *pos_ != '\n') ++pos_;
  token = std::string_view(s, size_t(pos_ - s));
  line_ = pos_line_;
  return true;
}

bool TextScanner::next_token_on_line(std::string_view& token) {
  if (!skip_to_token(false)) return false;
  const char* s = pos_;
  while (pos_ != end_ && !is_blank(*pos_) && *pos_ != '\n') ++pos_;
  token = std::string_view(s, size_t(pos_ - s));
  line_ = pos_line_;
  return true;
}

std::string_view TextScanner::expect_token(const char* what) {
  std::string_view t;
  if (!next_token(t)) fail(std::string("unexpected end of file, expected ") + what);
  return t;
}

namespace {

// The whole token as a T, with one optional leading '+' (which from_chars refuses).
template <class T>
std::errc parse_whole(std::string_view token, T& value) {
  const char* s = token.data();
  const char* e = s + token.size();
  if (e - s > 1 && *s == '+' && s[1] != '-' && s[1] != '+') ++s;
  auto r = std::from_chars(s, e, value);
  if (r.ec == std::errc() && r.ptr != e) return std::errc::invalid_argument;
  return r.ec;
}

}  // namespace

double TextScanner::to_double(std::string_view token) const {
  double v;
  std::errc ec = parse_whole(token, v);
  if (ec == std::errc()) return v;
  if (ec == std::errc::result_out_of_range) fail("number out of the range of a double: " + quote(token));
  fail("bad number " + quote(token));
}

float TextScanner::to_float(std::string_view token) const {
  float v;
  std::errc ec = parse_whole(token, v);
  if (ec == std::errc()) return v;
  if (ec == std::errc::result_out_of_range) fail("number out of the range of a float: " + quote(token));
  fail("bad number " + quote(token));
}

uint64_t TextScanner::to_uint(std::string_view token, uint64_t max, const char* what) const {
  uint64_t v = 0;
  const char* s = token.data();
  const char* e = s + token.size();
  if (s != e && *s == '+') ++s;
  auto r = std::from_chars(s, e, v);
  if (s == e || r.ptr != e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    fail(std::string("bad ") + what + " " + quote(token));
  if (r.ec == std::errc::result_out_of_range || v > max)
    fail(std::string(what) + " " + quote(token) + " is larger than " + std::to_string(max));
  return v;
}

void TextScanner::fail(const std::string& message) const { throw ParseError(name_, line_, message); }

void TextScanner::fail_at(size_t line, const std::string& message) const { throw ParseError(name_, line, message); }

std::string TextScanner::quote(std::string_view token) {
  std::string q = "'";
  if (token.size() > 40) {
    q.append(token.substr(0, 37));
    q += "...";
  } else {
    q.append(token);
  }
  for (char& c : q)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return q + "'";
}

}  // namespace mvcs::core
