#include "t2r/domain/source.hpp"

#include <algorithm>

namespace t2r::domain {

namespace {

// A UTF-8 byte order mark at the very start is not part of the text: editors hide it, and every reader (domains,
// tasks, plans, states, scenes, replies) skips it alike because it is dropped here, before positions are counted.
std::string without_bom(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  return text;
}

}  // namespace

SourceFile::SourceFile(std::string name, std::string text)
    : m_name(std::move(name)), m_text(without_bom(std::move(text))) {}

const std::vector<std::uint32_t>& SourceFile::line_starts() const {
  std::call_once(m_lines_once, [this] {
    m_line_starts.push_back(0);
    for (std::uint32_t i = 0; i < m_text.size(); ++i) {
      if (m_text[i] == '\n') m_line_starts.push_back(i + 1);
    }
  });
  return m_line_starts;
}

SourceFile::LineCol SourceFile::line_col(std::uint32_t offset) const {
  const auto& starts = line_starts();
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(m_text.size()));
  auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  auto line = static_cast<std::uint32_t>(it - starts.begin());
  return {line, offset - starts[line - 1] + 1};
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
  const auto& starts = line_starts();
  if (line == 0 || line > starts.size()) return {};
  std::uint32_t b = starts[line - 1];
  std::uint32_t e = line < starts.size() ? starts[line] : static_cast<std::uint32_t>(m_text.size());
  std::string_view v(m_text.data() + b, e - b);
  while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.remove_suffix(1);
  return v;
}

}  // namespace t2r::domain
