#include "core/render/TextFit.h"

#include <algorithm>

#include "core/render/BitmapFont.h"

namespace mvcs::core::render {

std::string fit_text(const std::string& text, int room, int scale) {
  if (text_width(text, scale) <= room) return text;
  const int advance = kGlyphAdvance * scale;
  // n characters and ".." take (n + 2) advances less the last gap.
  int n = (room + (kGlyphAdvance - kGlyphWidth) * scale) / advance - 2;
  if (n < 0) return "";
  return text.substr(0, size_t(n)) + "..";
}

std::vector<std::string> wrap_text(const std::string& text, int room, int scale, int max_lines) {
  std::vector<std::string> words;
  for (size_t at = 0; at < text.size();) {
    size_t end = std::min(text.find(' ', at), text.size());
    if (end > at) words.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  std::vector<std::string> lines;
  std::string line;
  for (size_t i = 0; i < words.size(); ++i) {
    std::string longer = line.empty() ? words[i] : line + " " + words[i];
    if (line.empty() || text_width(longer, scale) <= room) {
      line = std::move(longer);
      continue;
    }
    lines.push_back(fit_text(line, room, scale));
    line = words[i];
    if (int(lines.size()) + 1 >= std::max(1, max_lines)) {  // the last line takes the rest
      for (size_t j = i + 1; j < words.size(); ++j) line += " " + words[j];
      break;
    }
  }
  if (!line.empty()) lines.push_back(fit_text(line, room, scale));
  return lines;
}

void put_text(Image& image, int x, int y, const std::string& text, Rgba ink, int scale, std::vector<TextBox>* boxes,
              int box_dy) {
  if (text.empty()) return;
  draw_text(image, x, y, text, ink, scale);
  if (boxes) boxes->push_back({x, y + box_dy, x + text_width(text, scale), y + box_dy + text_height(scale), text});
}

}  // namespace mvcs::core::render
