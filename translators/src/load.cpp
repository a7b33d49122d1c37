#include "t2r/translators/load.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include <fmt/format.h>

#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::Expected;
using domain::SourceFilePtr;

Expected<SourceFilePtr> read_source(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      Diagnostics ds;
      ds.error("E001", fmt::format("cannot read '{}': it is a directory", path));
      return ds;
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      const int why = errno;  // what open(2) said: no such file, permission denied, ...
      Diagnostics ds;
      ds.error("E001", why != 0 ? fmt::format("cannot read '{}': {}", path, std::strerror(why))
                                : fmt::format("cannot read '{}'", path));
      return ds;
    }
    // Straight into one buffer of the file's size: a string stream would hold a large plan twice.
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec) text.reserve(size);
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (in.bad()) {
      Diagnostics ds;
      ds.error("E001", fmt::format("cannot read '{}'", path));
      return ds;
    }
  }
  if (text.find('\0') != std::string::npos) {
    Diagnostics ds;
    auto file = domain::make_source(path == "-" ? "<stdin>" : path, text);
    auto at = static_cast<std::uint32_t>(text.find('\0'));
    ds.error("E002", "this is not a text file (it contains a NUL byte)", domain::SourceRange{file, at, at + 1});
    return ds;
  }
  return domain::make_source(path == "-" ? "<stdin>" : path, std::move(text));
}

Language detect_language(const domain::SourceFile& file) {
  // The extension decides when it names a language, so a damaged .pddl file gets PDDL's diagnostics.
  const std::string ext = std::filesystem::path(file.name()).extension().string();
  if (ext == ".pddl") return Language::Pddl;
  if (ext == ".t2r" || ext == ".task") return Language::Native;
  const std::string& t = file.text();
  std::size_t i = 0;
  while (i < t.size()) {
    char c = t[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
    } else if (c == ';') {  // PDDL comment
      while (i < t.size() && t[i] != '\n') ++i;
    } else {
      return c == '(' ? Language::Pddl : Language::Native;
    }
  }
  return Language::Native;
}

Expected<domain::DomainPtr> load_domain(const std::string& path) {
  auto src = read_source(path);
  if (!src) return std::move(src.diagnostics());
  return detect_language(*src.value()) == Language::Pddl ? parse_pddl_domain(src.value())
                                                         : parse_native_domain(src.value());
}

Expected<domain::TaskPtr> load_task(const std::string& path, const domain::DomainPtr& domain) {
  auto src = read_source(path);
  if (!src) return std::move(src.diagnostics());
  return detect_language(*src.value()) == Language::Pddl ? parse_pddl_problem(src.value(), domain)
                                                         : parse_native_task(src.value(), domain);
}

Expected<LoadedProblem> load_problem(const std::string& domain_path, const std::string& problem_path) {
  auto d = load_domain(domain_path);
  if (!d) return std::move(d.diagnostics());
  auto t = load_task(problem_path, d.value());
  if (!t) {
    Diagnostics ds = d.diagnostics();
    ds.append(t.diagnostics());
    return ds;
  }
  Diagnostics warnings = d.diagnostics();
  warnings.append(t.diagnostics());
  return Expected<LoadedProblem>(LoadedProblem{d.value(), t.value()}, std::move(warnings));
}

Expected<Plan> load_plan(const std::string& path, const domain::Task& task, PlanFormat format) {
  auto src = read_source(path);
  if (!src) return std::move(src.diagnostics());
  auto text = read_plan_text(src.value(), format);
  if (!text) return std::move(text.diagnostics());
  return resolve_plan(text.value(), task);
}

Expected<CompactPlan> load_compact_plan(const std::string& path, const domain::Task& task, PlanFormat format) {
  auto src = read_source(path);
  if (!src) return std::move(src.diagnostics());
  return read_compact_plan(src.value(), task, format);
}

}  // namespace t2r::translators
