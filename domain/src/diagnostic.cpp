#include "t2r/domain/diagnostic.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/domain/text.hpp"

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

// The bytes of a source line as the characters a terminal shows: a valid UTF-8 sequence is one character, a tab
// stays a tab, and a control byte or a byte of no valid sequence (a damaged or binary file) is shown as '?'.
struct ShownChar {
  std::uint32_t begin;  // its first byte in the line
  std::uint8_t size;    // its bytes
  bool plain;           // shown as its bytes, else as '?'
};

struct Shown {
  std::vector<ShownChar> chars;
  std::size_t bytes = 0;
  // The index of the character holding `byte`, chars.size() for the end of the line.
  std::size_t char_of_byte(std::size_t byte) const {
    if (byte >= bytes) return chars.size();
    auto it = std::upper_bound(chars.begin(), chars.end(), byte,
                               [](std::size_t b, const ShownChar& c) { return b < c.begin; });
    return static_cast<std::size_t>(it - chars.begin()) - 1;
  }
};

// A well-formed sequence a terminal may show: the C1 controls (U+0080-U+009F, terminal escapes such as U+009B) not.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const std::size_t n = utf8_sequence_length(s, i);
  if (n == 2 && static_cast<unsigned char>(s[i]) == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0) return 0;
  return n;
}

Shown shown_line(std::string_view line) {
  Shown out;
  out.bytes = line.size();
  out.chars.reserve(line.size());
  for (std::size_t i = 0; i < line.size();) {
    const auto u = static_cast<unsigned char>(line[i]);
    std::size_t n = u < 0x80 ? 1 : utf8_length(line, i);
    if (n == 0) n = 1;
    const bool plain = u >= 0x80 ? n > 1 : (u >= 0x20 && u != 0x7f) || line[i] == '\t';
    out.chars.push_back(ShownChar{static_cast<std::uint32_t>(i), static_cast<std::uint8_t>(n), plain});
    i += n;
  }
  return out;
}

// The source line, then a caret under the range (tildes for its rest on the same line). A line longer than a
// terminal is cut to a window around the caret, marked with "..." where it was cut.
void append_snippet(std::string& out, const SourceRange& r) {
  if (!r.valid()) return;
  constexpr std::size_t k_width = 120;
  auto lc = r.file->line_col(r.begin);
  std::string_view whole = r.file->line_text(lc.line);
  const std::size_t caret_byte = std::min<std::size_t>(lc.column - 1, whole.size());
  // Only the bytes around the caret are looked at, so a diagnostic costs the same on a line of a megabyte: 4 bytes a
  // character at most, so the slice holds the whole 120-character window wherever the caret is.
  constexpr std::size_t k_slice = 4 * k_width;
  std::size_t wb = caret_byte > k_slice ? caret_byte - k_slice : 0;
  while (wb > 0 && (static_cast<unsigned char>(whole[wb]) & 0xc0) == 0x80) --wb;  // a character's first byte
  const std::size_t we = std::min(whole.size(), caret_byte + k_slice);
  std::string_view line = whole.substr(wb, we - wb);
  if (line.find('\0') != std::string_view::npos) return;  // a binary file's bytes say nothing to a reader
  const Shown shown = shown_line(line);
  const std::size_t first_byte = caret_byte - wb;
  const std::size_t caret = shown.char_of_byte(first_byte);
  const std::size_t len_bytes = r.end > r.begin ? r.end - r.begin : 1;
  std::size_t stop = shown.char_of_byte(std::min(first_byte + len_bytes, line.size()));
  if (stop <= caret) stop = caret + 1;
  std::size_t from = 0;
  std::size_t to = shown.chars.size();
  if (to > k_width || wb > 0 || we < whole.size()) {
    from = caret > k_width / 3 ? caret - k_width / 3 : 0;
    to = std::min(to, from + k_width);
    if (to - from < k_width) from = to > k_width ? to - k_width : 0;
  }
  const std::string head = from > 0 || wb > 0 ? "..." : "";
  std::string text = head;
  for (std::size_t i = from; i < to; ++i) {
    const ShownChar& c = shown.chars[i];
    if (c.plain)
      text.append(line, c.begin, c.size);
    else
      text += '?';
  }
  if (to < shown.chars.size() || we < whole.size()) text += "...";
  std::string number = std::to_string(lc.line);
  out += fmt::format(" {} | {}\n", number, text);
  std::string marker(head.size(), ' ');
  for (std::size_t i = from; i < caret && i < to; ++i) marker += line[shown.chars[i].begin] == '\t' ? '\t' : ' ';
  marker += '^';
  for (std::size_t i = caret + 1; i < stop && i < to; ++i) marker += '~';
  out += fmt::format(" {} | {}\n", std::string(number.size(), ' '), marker);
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

std::size_t default_diagnostic_limit() {
  if (const char* env = std::getenv("T2R_MAX_DIAGNOSTICS"); env && *env) {
    char* end = nullptr;
    unsigned long long v = std::strtoull(env, &end, 10);
    if (end && *end == '\0') return v == 0 ? static_cast<std::size_t>(-1) : static_cast<std::size_t>(v);
  }
  return 50;
}

std::string render(const Diagnostics& ds) { return render(ds, default_diagnostic_limit()); }

std::string render(const Diagnostics& ds, std::size_t limit) {
  std::string out;
  std::size_t shown = 0, errors = 0, warnings = 0;
  for (const auto& d : ds) {
    if (shown < limit) {
      out += render(d);
      ++shown;
    } else {
      (d.severity == Severity::Error ? errors : warnings) += 1;
    }
  }
  if (errors + warnings > 0)
    out += fmt::format("... and {} more ({} error{}, {} warning{}; T2R_MAX_DIAGNOSTICS=0 prints all)\n",
                       errors + warnings, errors, errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s");
  return out;
}

namespace {

// The case-insensitive edit distance of a and b when it is at most `bound`, else bound + 1. Only the band of
// width 2 * bound + 1 around the diagonal is computed, and a row whose best is past the bound ends the scan, so a
// candidate costs O(length * bound) however long the name someone typed (or a fuzzer or a model produced).
std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t bound) {
  const std::size_t over = bound + 1;
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > bound) return over;
  thread_local std::vector<std::size_t> prev, cur;
  prev.assign(b.size() + 1, over);
  cur.assign(b.size() + 1, over);
  for (std::size_t j = 0; j <= std::min(b.size(), bound); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    const std::size_t lo = i > bound ? i - bound : 1;
    const std::size_t hi = std::min(b.size(), i + bound);
    cur[lo - 1] = lo == 1 && i <= bound ? i : over;
    std::size_t best = cur[lo - 1];
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t sub = prev[j - 1] + (to_lower(a[i - 1]) == to_lower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub, over});
      best = std::min(best, cur[j]);
    }
    if (hi < b.size()) cur[hi + 1] = over;
    if (best > bound) return over;
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The characters of a name by count, case-insensitively: `shared(b)` is the size of the multiset intersection with b.
// An alignment pairs at most that many equal characters, and each other character of the longer name takes an edit
// of its own, so the edit distance is at least max(|a|, |b|) - shared(b): one pass that rules out most candidates
// before the quadratic scan.
class CharCounts {
 public:
  explicit CharCounts(std::string_view s) {
    for (char c : s) ++m_counts[static_cast<unsigned char>(to_lower(c))];
  }
  std::size_t shared(std::string_view b) const {
    std::array<std::uint32_t, 256> left = m_counts;
    std::size_t n = 0;
    for (char c : b) {
      std::uint32_t& k = left[static_cast<unsigned char>(to_lower(c))];
      if (k > 0) {
        --k;
        ++n;
      }
    }
    return n;
  }

 private:
  std::array<std::uint32_t, 256> m_counts{};
};

bool starts_with_nocase(std::string_view s, std::string_view prefix) {
  if (prefix.size() > s.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (to_lower(s[i]) != to_lower(prefix[i])) return false;
  return true;
}

}  // namespace

std::vector<std::string> suggest(std::string_view name, const std::vector<std::string>& candidates,
                                 std::size_t max_results) {
  // Allow roughly one edit per three characters, at least one.
  const std::size_t limit = std::max<std::size_t>(1, (name.size() + 2) / 3);
  const CharCounts counts(name);
  std::vector<std::pair<std::size_t, const std::string*>> scored;
  for (const auto& c : candidates) {
    const bool prefix = name.size() >= 3 && (starts_with_nocase(c, name) || starts_with_nocase(name, c));
    const bool far = std::max(name.size(), c.size()) - counts.shared(c) > limit;
    const std::size_t d = far ? limit + 1 : bounded_edit_distance(name, c, limit);
    if (d <= limit || prefix) scored.emplace_back(std::min(d, limit), &c);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (auto& [d, c] : scored) {
    if (out.size() == max_results) break;
    if (std::find(out.begin(), out.end(), *c) == out.end()) out.push_back(*c);
  }
  return out;
}

std::string spoken_list(const std::vector<std::string>& items, std::string_view last) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? last : std::string_view(", ");
    out += items[i];
  }
  return out;
}

std::string did_you_mean(const std::vector<std::string>& s) {
  if (s.empty()) return {};
  std::vector<std::string> quoted;
  for (const auto& x : s) quoted.push_back("'" + x + "'");
  return "did you mean " + spoken_list(quoted, " or ") + "?";
}

std::string unknown_choice(std::string_view what, std::string_view value, const std::vector<std::string>& choices) {
  std::string out = fmt::format("unknown {} '{}': expected one of ", what, value);
  for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + choices[i];
  std::string hint = did_you_mean(suggest(value, choices));
  return hint.empty() ? out : out + "; " + hint;
}

}  // namespace t2r::domain
