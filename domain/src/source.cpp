#include "t2r/domain/source.hpp"

#include <algorithm>
#include <cstring>

namespace t2r::domain {

SourceFile::SourceFile(std::string name, std::string text) : m_name(std::move(name)), m_text(std::move(text)) {
  // A UTF-8 byte order mark at the very start is not part of the text: editors hide it, and every reader (domains,
  // tasks, plans, states, scenes, replies) skips it alike because it is dropped here, before positions are counted.
  if (std::string_view(m_text).substr(0, 3) == "\xEF\xBB\xBF") m_text.erase(0, 3);
}

const std::vector<std::uint32_t>& SourceFile::line_starts() const {
  std::call_once(m_lines_once, [this] {
    m_line_starts.push_back(0);
    // memchr finds the line ends a machine word or a vector at a time.
    const char* const begin = m_text.data();
    const char* const end = begin + m_text.size();
    for (const char* p = begin; p < end;) {
      const auto* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      if (!nl) break;
      m_line_starts.push_back(static_cast<std::uint32_t>(nl - begin + 1));
      p = nl + 1;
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
