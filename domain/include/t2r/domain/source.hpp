// Source text and positions.
//
// Overview: a SourceFile owns the text of one input (a file, a string, an LLM reply) and maps byte offsets to
// 1-based line and column. A SourceRange is a half-open byte range in one file. Model objects never store positions;
// parsers keep them in side tables (see DomainLocations) so diagnostics can point into the user's text.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace t2r::domain {

class SourceFile {
 public:
  SourceFile(std::string name, std::string text);

  const std::string& name() const { return m_name; }
  const std::string& text() const { return m_text; }

  struct LineCol {
    std::uint32_t line = 0;    // 1-based
    std::uint32_t column = 0;  // 1-based, in bytes
  };
  LineCol line_col(std::uint32_t offset) const;
  // The text of the 1-based line, without its line break.
  std::string_view line_text(std::uint32_t line) const;

 private:
  // The offsets lines start at, found when a position is first asked for (most inputs never are: a plan of a
  // million lines that validates needs none).
  const std::vector<std::uint32_t>& line_starts() const;

  std::string m_name;
  std::string m_text;
  mutable std::once_flag m_lines_once;
  mutable std::vector<std::uint32_t> m_line_starts;
};

using SourceFilePtr = std::shared_ptr<const SourceFile>;

inline SourceFilePtr make_source(std::string name, std::string text) {
  return std::make_shared<const SourceFile>(std::move(name), std::move(text));
}

struct SourceRange {
  SourceFilePtr file;  // null: no position (e.g. a model built in code)
  std::uint32_t begin = 0;
  std::uint32_t end = 0;

  bool valid() const { return file != nullptr; }
};

}  // namespace t2r::domain
