// The names the docs list by hand are those of the tables the code reads (heuristics(), `t2r bench --help`'s
// methods), so a heuristic or a method added, renamed or dropped fails here until its page says so.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/search/heuristic.hpp"
#include "t2r_test/cli.hpp"

namespace {

using t2r_test::run_cli;
using t2r_test::slurp;
using t2r_test::source_dir;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The first cell of a Markdown table row ("| a | b |" gives "a").
std::string first_cell(const std::string& row) {
  auto end = row.find(" |", 2);
  return row.substr(2, end == std::string::npos ? std::string::npos : end - 2);
}

// The `quoted` parts of a cell, in order.
std::vector<std::string> backticked(const std::string& cell) {
  std::vector<std::string> out;
  for (auto open = cell.find('`'); open != std::string::npos; open = cell.find('`', open)) {
    auto close = cell.find('`', open + 1);
    if (close == std::string::npos) break;
    out.push_back(cell.substr(open + 1, close - open - 1));
    open = close + 1;
  }
  return out;
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("docs/planner.md has one --heuristic row for each heuristic of the engine's table", "[docs][cli]") {
  // Rows such as "| `--heuristic lmcut` (A* default) | ..." and "| `--heuristic hmax`, `blind` | ...".
  const std::string flag = "--heuristic ";
  std::vector<std::string> documented;
  for (const auto& line : lines_of(slurp(source_dir() / "docs" / "planner.md"))) {
    if (line.rfind("| `" + flag, 0) != 0) continue;
    for (auto name : backticked(first_cell(line))) {
      if (name.rfind(flag, 0) == 0) name.erase(0, flag.size());
      documented.push_back(name);
    }
  }
  std::vector<std::string> table;
  for (const auto& h : t2r::engine::search::heuristics()) table.emplace_back(h.name);
  CHECK(sorted(documented) == sorted(table));
}

TEST_CASE("docs/benchmark.md's Methods table names every method of `t2r bench --help` once", "[docs][cli]") {
  std::vector<std::string> documented;
  const auto page = lines_of(slurp(source_dir() / "docs" / "benchmark.md"));
  auto at = std::find(page.begin(), page.end(), "## Methods");
  REQUIRE(at != page.end());
  at += 2;  // the blank line, then the table
  REQUIRE(at + 1 < page.end());
  REQUIRE(at->rfind("| name |", 0) == 0);
  for (at += 2; at != page.end() && at->rfind("| ", 0) == 0; ++at)
    for (const auto& name : backticked(first_cell(*at))) documented.push_back(name);

  auto help = run_cli("bench --help");
  REQUIRE(help.exit_code == 0);
  std::vector<std::string> listed;
  const auto out = lines_of(help.out);
  auto methods = std::find(out.begin(), out.end(), "Methods (--methods):");
  REQUIRE(methods != out.end());
  for (auto it = methods + 1; it != out.end() && it->rfind("  ", 0) == 0; ++it) {
    std::istringstream words(*it);
    std::string name;
    words >> name;
    listed.push_back(name);
  }
  REQUIRE(listed.size() >= 10);
  CHECK(sorted(documented) == sorted(listed));
}
