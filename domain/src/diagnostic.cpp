#include "t2r/domain/diagnostic.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"

namespace t2r::domain {

Diagnostic make_error(std::string code, std::string message, SourceRange range) {
  return Diagnostic{Severity::Error, std::move(code), std::move(message), std::move(range), {}};
}

Diagnostic make_warning(std::string code, std::string message, SourceRange range) {
  return Diagnostic{Severity::Warning, std::move(code), std::move(message), std::move(range), {}};
}

bool Diagnostics::has_errors() const {
  return std::any_of(m_items.begin(), m_items.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

std::string location_string(const SourceRange& r) {
  if (!r.valid()) return {};
  auto lc = r.file->line_col(r.begin);
  return fmt::format("{}:{}:{}", r.file->name(), lc.line, lc.column);
}

namespace {

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// The source line, then a caret under the range (tildes for its rest on the same line).
void append_snippet(std::string& out, const SourceRange& r) {
  if (!r.valid()) return;
  auto lc = r.file->line_col(r.begin);
  std::string_view line = r.file->line_text(lc.line);
  std::string shown;
  for (char c : line) {
    auto u = static_cast<unsigned char>(c);
    shown += (u < 0x20 && c != '\t') || u == 0x7f ? '?' : c;
  }
  std::string number = std::to_string(lc.line);
  out += fmt::format(" {} | {}\n", number, shown);
  std::string pad(number.size(), ' ');
  std::string marker;
  for (std::uint32_t i = 1; i < lc.column && i - 1 < shown.size(); ++i) marker += shown[i - 1] == '\t' ? '\t' : ' ';
  marker += '^';
  std::uint32_t len = r.end > r.begin ? r.end - r.begin : 1;
  std::size_t room = shown.size() >= lc.column ? shown.size() - lc.column : 0;
  for (std::uint32_t i = 1; i < len && i <= room; ++i) marker += '~';
  out += fmt::format(" {} | {}\n", pad, marker);
}

}  // namespace

std::string render(const Diagnostic& d) {
  std::string out;
  std::string where = location_string(d.range);
  if (where.empty() && d.range.file) where = d.range.file->name();
  if (!where.empty()) out += where + ": ";
  out += fmt::format("{}[{}]: {}\n", severity_word(d.severity), d.code, d.message);
  append_snippet(out, d.range);
  for (const auto& n : d.notes) {
    std::string nw = location_string(n.range);
    out += nw.empty() ? fmt::format("note: {}\n", n.message) : fmt::format("{}: note: {}\n", nw, n.message);
    append_snippet(out, n.range);
  }
  return out;
}

std::string render(const Diagnostics& ds) {
  std::string out;
  for (const auto& d : ds) out += render(d);
  return out;
}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::vector<std::string> suggest(std::string_view name, const std::vector<std::string>& candidates,
                                 std::size_t max_results) {
  std::string key = to_lower(name);
  // Allow roughly one edit per three characters, at least one.
  std::size_t limit = std::max<std::size_t>(1, (key.size() + 2) / 3);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) {
    std::string lc = to_lower(c);
    std::size_t d = edit_distance(key, lc);
    bool prefix = key.size() >= 3 && (lc.rfind(key, 0) == 0 || key.rfind(lc, 0) == 0);
    if (d <= limit || prefix) scored.emplace_back(prefix ? std::min(d, limit) : d, c);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (auto& [d, c] : scored) {
    if (out.size() == max_results) break;
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

std::string did_you_mean(const std::vector<std::string>& s) {
  if (s.empty()) return {};
  std::string out = "did you mean '" + s[0] + "'";
  for (std::size_t i = 1; i < s.size(); ++i) out += (i + 1 == s.size() ? " or '" : ", '") + s[i] + "'";
  return out + "?";
}

}  // namespace t2r::domain
