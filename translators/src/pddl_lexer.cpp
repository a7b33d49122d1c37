#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string_view>

#include <fmt/format.h>

#include "pddl_sexpr.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators::pddl {

using domain::SourceRange;

bool SExpr::is(std::string_view lower) const { return !is_list && domain::equals_lower(atom, lower); }

namespace {

// Which bytes are spaces and which make up PDDL names, variables, keywords and numbers, looked up in one table.
enum CharClass : std::uint8_t { k_other = 0, k_space = 1, k_atom = 2 };

constexpr std::array<std::uint8_t, 256> char_classes() {
  std::array<std::uint8_t, 256> t{};
  for (unsigned char c : std::string_view(" \t\r\n\f\v")) t[c] = k_space;
  for (int c = 'a'; c <= 'z'; ++c) t[static_cast<unsigned char>(c)] = k_atom;
  for (int c = 'A'; c <= 'Z'; ++c) t[static_cast<unsigned char>(c)] = k_atom;
  for (int c = '0'; c <= '9'; ++c) t[static_cast<unsigned char>(c)] = k_atom;
  for (unsigned char c : std::string_view("-_?:=<>+*/.!@#$%&^~[]")) t[c] = k_atom;
  return t;
}

constexpr std::array<std::uint8_t, 256> k_classes = char_classes();

bool is_space(char c) { return k_classes[static_cast<unsigned char>(c)] == k_space; }
bool is_atom_char(char c) { return k_classes[static_cast<unsigned char>(c)] == k_atom; }

Pragma read_pragma(std::string_view line, std::uint32_t offset, std::uint32_t begin, std::uint32_t end) {
  Pragma p;
  p.begin = begin;
  p.end = end;
  std::size_t i = 0;
  auto word = [&](std::size_t& b) {
    while (i < line.size() && is_space(line[i])) ++i;
    b = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    return line.substr(b, i - b);
  };
  std::size_t b = 0;
  p.key = std::string(word(b));
  std::size_t rest = i;
  while (rest < line.size() && is_space(line[rest])) ++rest;
  std::size_t rest_end = line.size();
  while (rest_end > rest && is_space(line[rest_end - 1])) --rest_end;
  p.rest = std::string(line.substr(rest, rest_end - rest));
  for (;;) {
    std::string_view w = word(b);
    if (w.empty()) break;
    p.words.emplace_back(w);
    p.word_ranges.emplace_back(static_cast<std::uint32_t>(offset + b),
                               static_cast<std::uint32_t>(offset + b + w.size()));
  }
  return p;
}

}  // namespace

Parsed parse_sexpr(const domain::SourceFilePtr& file, domain::Diagnostics& diags) {
  const std::string& s = file->text();
  auto range = [&](std::size_t b, std::size_t e) {
    return SourceRange{file, static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
  };
  Parsed out;
  // The open lists, innermost last, and the items read inside them, all in one vector: `firsts[k]` is where the items
  // of open list k begin. A list's items are moved into a vector of their exact size when it closes, so each list
  // allocates once and the work is linear.
  std::vector<SExpr> stack;
  std::vector<std::size_t> firsts;
  std::vector<SExpr> pending;
  bool too_deep = false;
  bool reported_char = false;
  std::size_t skipped_depth = 0;  // lists opened past max_depth, which are read but dropped
  auto push = [&](SExpr e) {
    if (stack.empty())
      out.top.push_back(std::move(e));
    else
      pending.push_back(std::move(e));
  };
  auto close = [&](std::size_t end) {
    SExpr e = std::move(stack.back());
    stack.pop_back();
    const auto first = pending.begin() + static_cast<std::ptrdiff_t>(firsts.back());
    firsts.pop_back();
    e.items.assign(std::make_move_iterator(first), std::make_move_iterator(pending.end()));
    pending.erase(first, pending.end());
    e.end = static_cast<std::uint32_t>(end);
    push(std::move(e));
  };
  std::size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (is_space(c)) {
      ++i;
    } else if (c == ';') {
      std::size_t b = i;
      while (i < s.size() && s[i] != '\n') ++i;
      std::size_t k = b;
      while (k < i && (s[k] == ';' || s[k] == ' ' || s[k] == '\t')) ++k;
      if (i - k >= 4 && s.compare(k, 4, "t2r:") == 0) {
        std::size_t body = k + 4;
        out.pragmas.push_back(read_pragma(std::string_view(s).substr(body, i - body), static_cast<std::uint32_t>(body),
                                          static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(i)));
      }
    } else if (c == '(') {
      if (stack.size() >= max_depth) {
        if (!too_deep)
          diags.error("E550", fmt::format("expressions nest deeper than {} levels", max_depth), range(i, i + 1));
        too_deep = true;
        ++skipped_depth;
      } else {
        SExpr e;
        e.is_list = true;
        e.begin = static_cast<std::uint32_t>(i);
        stack.push_back(std::move(e));
        firsts.push_back(pending.size());
      }
      ++i;
    } else if (c == ')') {
      if (skipped_depth > 0) {
        --skipped_depth;
      } else if (stack.empty()) {
        diags.error("E152", "unexpected ')': no '(' is open here", range(i, i + 1));
      } else {
        close(i + 1);
      }
      ++i;
    } else if (is_atom_char(c)) {
      // A '?' starts a variable even right after a name, as Fast Downward and VAL read `(aircraft?a)`.
      std::size_t b = i;
      ++i;
      while (i < s.size() && is_atom_char(s[i]) && s[i] != '?') ++i;
      if (skipped_depth == 0) {
        SExpr e;
        e.atom = std::string_view(s).substr(b, i - b);
        e.begin = static_cast<std::uint32_t>(b);
        e.end = static_cast<std::uint32_t>(i);
        push(std::move(e));
      }
    } else {
      if (!reported_char) {
        auto u = static_cast<unsigned char>(c);
        std::string shown = (u >= 0x20 && u < 0x7f) ? fmt::format("'{}'", c) : fmt::format("byte 0x{:02x}", u);
        diags.error("E150", fmt::format("unexpected character {} in PDDL", shown), range(i, i + 1));
        reported_char = true;
      }
      ++i;
    }
  }
  if (!stack.empty()) {
    auto& d = diags.error("E151", "'(' is not closed: the file ends before its ')'",
                          range(stack.back().begin, stack.back().begin + 1));
    if (stack.size() > 1)
      d.note(
          fmt::format("{} parentheses are still open at the end of the file; the outermost opens here", stack.size()),
          range(stack.front().begin, stack.front().begin + 1));
    // Keep what was read, so that later checks do not report the missing parts as well.
    while (!stack.empty()) close(s.size());
  }
  return out;
}

}  // namespace t2r::translators::pddl
