// Test helpers for the PDDL and plan readers: fixture files and diagnostics as one-line strings.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"

namespace t2r_test {

inline t2r::domain::SourceFilePtr pddl_fixture(const std::string& name) {
  std::string path = std::string(T2R_SOURCE_DIR) + "/tests/fixtures/pddl/" + name;
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return t2r::domain::make_source(name, ss.str());
}

// "name:line:col: CODE: message" for each diagnostic, in order.
inline std::vector<std::string> diagnostic_lines(const t2r::domain::Diagnostics& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds)
    out.push_back(fmt::format("{}: {}: {}", t2r::domain::location_string(d.range), d.code, d.message));
  return out;
}

inline std::string first_diagnostic(const t2r::domain::Diagnostics& ds) {
  auto v = diagnostic_lines(ds);
  return v.empty() ? std::string("(none)") : v.front();
}

}  // namespace t2r_test
