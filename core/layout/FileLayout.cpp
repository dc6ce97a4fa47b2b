#include "core/layout/FileLayout.h"

namespace mvcs::core::layout {

void LayoutBuilder::flush() {
  if (pending_.empty()) return;
  layout_.items.push_back({Item::Kind::Literal, 0, uint32_t(layout_.literals.size())});
  layout_.literals.push_back(std::move(pending_));
  pending_.clear();
}

void LayoutBuilder::literal(std::string_view bytes) { pending_.append(bytes); }

void LayoutBuilder::element(uint8_t element, std::string_view actual, std::string_view regular) {
  flush();
  if (next_.size() <= element) next_.resize(element + 1, 0);
  uint32_t index = next_[element]++;
  if (actual != regular) {
    layout_.exceptions.push_back({element, index, uint32_t(layout_.literals.size())});
    layout_.literals.emplace_back(actual);
  }
  auto& items = layout_.items;
  if (!items.empty() && items.back().kind == Item::Kind::Elements && items.back().element == element)
    ++items.back().value;
  else
    items.push_back({Item::Kind::Elements, element, 1});
}

void end_runs(FileLayout& layout, size_t kinds) {
  // The last run of a kind covers the rest of its records: later records of the kind
  // can only come from runs, so the run that ends the kind may say "the rest".
  std::vector<bool> seen(kinds, false);
  for (auto it = layout.items.rbegin(); it != layout.items.rend(); ++it) {
    if (it->kind != Item::Kind::Elements || it->element >= kinds || seen[it->element]) continue;
    seen[it->element] = true;
    it->value = kRest;
  }
  std::stable_sort(layout.exceptions.begin(), layout.exceptions.end(), [](const Exception& a, const Exception& b) {
    return a.element != b.element ? a.element < b.element : a.index < b.index;
  });
}

FileLayout LayoutBuilder::finish(std::vector<NumberStyle> styles, std::string eol, std::vector<std::string> texts) {
  flush();
  end_runs(layout_, next_.size());
  layout_.styles = std::move(styles);
  layout_.eol = std::move(eol);
  layout_.texts = std::move(texts);
  FileLayout out = std::move(layout_);
  layout_ = FileLayout{};
  next_.clear();
  return out;
}

}  // namespace mvcs::core::layout
