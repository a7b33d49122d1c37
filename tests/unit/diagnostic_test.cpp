#include <algorithm>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include <catch2/catch.hpp>

#include "t2r/domain/diagnostic.hpp"

using namespace t2r::domain;

TEST_CASE("diagnostics render with file:line:column, the line and a caret") {
  auto f = make_source("kitchen.t2r", "domain kitchen\nFruits(Pick, Slice)\n");
  Diagnostic d = make_error("E203", "unknown group 'Fruits'", SourceRange{f, 15, 21});
  d.note("did you mean 'Fruit'?");
  CHECK(render(d) ==
        "kitchen.t2r:2:1: error[E203]: unknown group 'Fruits'\n"
        " 2 | Fruits(Pick, Slice)\n"
        "   | ^~~~~~\n"
        "note: did you mean 'Fruit'?\n");
}

TEST_CASE("line and column are 1-based and survive the end of the text") {
  auto f = make_source("x", "ab\ncd");
  CHECK(f->line_col(0).line == 1);
  CHECK(f->line_col(4).line == 2);
  CHECK(f->line_col(4).column == 2);
  CHECK(f->line_col(1000).line == 2);
  CHECK(f->line_text(2) == "cd");
  CHECK(f->line_text(3).empty());
}

TEST_CASE("suggestions find near misses case-insensitively") {
  std::vector<std::string> names{"Fridge", "Faucet", "Knife", "ButterKnife"};
  CHECK(suggest("fridg", names) == std::vector<std::string>{"Fridge"});
  CHECK(suggest("knif", names).front() == "Knife");
  CHECK(suggest("Zebra", names).empty());
  CHECK(did_you_mean({"A", "B"}) == "did you mean 'A' or 'B'?");
  CHECK(did_you_mean({}).empty());
}

namespace {

// The full edit distance, case-insensitive: what suggest() ranked by before its scan was bounded.
std::size_t full_distance(const std::string& a, const std::string& b) {
  auto low = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  std::vector<std::vector<std::size_t>> t(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) t[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) t[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j)
      t[i][j] = std::min({t[i - 1][j] + 1, t[i][j - 1] + 1, t[i - 1][j - 1] + (low(a[i - 1]) == low(b[j - 1]) ? 0 : 1)});
  return t[a.size()][b.size()];
}

bool has_prefix(const std::string& s, const std::string& p) {
  auto low = [](std::string x) {
    for (char& c : x) c = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    return x;
  };
  return low(s).rfind(low(p), 0) == 0;
}

}  // namespace

TEST_CASE("suggestions are the candidates within one edit per three characters, or sharing a prefix, nearest first") {
  // Random names over a small alphabet (so that near misses are common), each checked against the full distance.
  std::uint32_t seed = 12345;
  auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
  // A small alphabet makes near misses common; a larger one makes most candidates far (ruled out by their letters).
  std::string_view alphabet = "abcAB";
  auto word = [&](std::size_t max_len) {
    std::string w(next() % (max_len + 1), 'a');
    for (char& c : w) c = alphabet[(next() >> 8) % alphabet.size()];
    return w;
  };
  for (int round = 0; round < 600; ++round) {
    if (round == 300) alphabet = "abcdefgABCD";
    std::vector<std::string> names;
    for (int i = 0; i < 12; ++i) names.push_back(word(9));
    const std::string key = word(9);
    const std::size_t limit = std::max<std::size_t>(1, (key.size() + 2) / 3);
    std::vector<std::pair<std::size_t, std::string>> expect;
    for (const auto& n : names) {
      const std::size_t d = full_distance(key, n);
      const bool prefix = key.size() >= 3 && (has_prefix(n, key) || has_prefix(key, n));
      if (d <= limit || prefix) expect.emplace_back(std::min(d, limit), n);
    }
    std::stable_sort(expect.begin(), expect.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::string> want;
    for (const auto& [d, n] : expect)
      if (want.size() < 3 && std::find(want.begin(), want.end(), n) == want.end()) want.push_back(n);
    INFO("key '" << key << "'");
    CHECK(suggest(key, names) == want);
  }
}

TEST_CASE("a name of ten thousand characters gets its suggestions from the same rule") {
  std::string long_name(10000, 'x');
  std::string near = long_name;
  near[5000] = 'y';
  std::vector<std::string> names{near, "x", std::string(9000, 'x'), "Fridge"};
  // One edit away, and the candidate 'x'-prefixed ones share a prefix with it.
  auto got = suggest(long_name, names);
  REQUIRE(!got.empty());
  CHECK(got.front() == near);
  CHECK(std::find(got.begin(), got.end(), "Fridge") == got.end());
}

TEST_CASE("the caret lines up under UTF-8 text, and a damaged byte is shown as '?'") {
  // "é" is two bytes and one character: the caret goes one place after it, not two.
  auto f = make_source("k.t2r", "caf\xc3\xa9 Fruits\n");
  CHECK(render(make_error("E203", "unknown group 'Fruits'", SourceRange{f, 6, 12})) ==
        "k.t2r:1:7: error[E203]: unknown group 'Fruits'\n"
        " 1 | caf\xc3\xa9 Fruits\n"
        "   |      ^~~~~~\n");
  auto bad = make_source("b.pddl", "(a \xff\xc3 b\x01)");
  CHECK(render(make_error("E150", "unexpected character", SourceRange{bad, 6, 7})) ==
        "b.pddl:1:7: error[E150]: unexpected character\n"
        " 1 | (a ?? b?)\n"
        "   |       ^\n");
  // U+009B, a terminal escape in UTF-8, and an overlong '/' are not passed through either.
  auto esc = make_source("e.pddl", "x\xc2\x9b[2Jy \xc0\xaf z");
  CHECK(render(make_error("E150", "here", SourceRange{esc, 0, 1})).find(" 1 | x??[2Jy ?? z\n") != std::string::npos);
  // A line of a binary file (with a NUL byte) is not shown at all.
  auto binary = make_source("bin", std::string("ab\0cd\xff", 6));
  CHECK(render(make_error("E002", "not text", SourceRange{binary, 2, 3})) == "bin:1:3: error[E002]: not text\n");
}

TEST_CASE("a line longer than a terminal is shown as a window around the caret") {
  std::string line = "(define (problem p) (:init";
  while (line.size() < 5000) line += " (at ball" + std::to_string(line.size()) + " rooma)";
  const std::uint32_t at = 3000;
  auto f = make_source("p.pddl", line + "\n");
  const std::string text = render(make_error("E210", "here", SourceRange{f, at, at + 4}));
  const std::string excerpt = "..." + line.substr(at - 40, 120) + "...";
  const std::string marker = std::string(3 + 40, ' ') + "^~~~";
  CHECK(text == "p.pddl:1:3001: error[E210]: here\n 1 | " + excerpt + "\n   | " + marker + "\n");
  // Near the start of the line the window begins at the first character.
  const std::string early = render(make_error("E210", "here", SourceRange{f, 8, 15}));
  CHECK(early.find(" 1 | " + line.substr(0, 120) + "...\n") != std::string::npos);
  CHECK(early.find("   |         ^~~~~~~\n") != std::string::npos);
}

TEST_CASE("a megabyte line with thousands of findings: each excerpt is the window around its caret, and at most the "
          "limit is printed") {
  std::string line;
  for (int i = 0; i < 8000; ++i) line += fmt::format("(unused-predicate-{:05d} ?x) ", i);
  auto f = make_source("big.pddl", line + "\n");
  Diagnostics ds;
  for (int i = 0; i < 8000; ++i) {
    auto at = static_cast<std::uint32_t>(line.find(fmt::format("unused-predicate-{:05d}", i)));
    ds.warning("W999", fmt::format("predicate {} is never used", i), SourceRange{f, at, at + 22});
  }
  ds.error("E999", "and one error", SourceRange{f, 1, 5});
  std::string all = render(ds, static_cast<std::size_t>(-1));
  // Every excerpt is cut to the window (3 + 120 + 3 characters), wherever its caret is.
  std::istringstream lines(all);
  std::size_t excerpts = 0;
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind(" 1 | ", 0) != 0) continue;
    ++excerpts;
    CHECK(l.size() <= 5 + 126);
  }
  CHECK(excerpts == 8001);
  CHECK(all.find(" 1 | ...(unused-predicate-04000 ?x)") == std::string::npos);  // the caret is a third in, not first
  CHECK(all.find("unused-predicate-04000 ?x) (unused-predicate-04001") != std::string::npos);
  std::string capped = render(ds, 50);
  CHECK(std::count(capped.begin(), capped.end(), '^') == 50);
  CHECK(capped.substr(capped.rfind("... and")) ==
        "... and 7951 more (1 error, 7950 warnings; T2R_MAX_DIAGNOSTICS=0 prints all)\n");
}
