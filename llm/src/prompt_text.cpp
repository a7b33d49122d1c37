#include "prompt_text.hpp"

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/translators/constraint_statement.hpp"

namespace t2r::llm::detail {

std::string trim_end(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

bool starts(std::string_view line, std::string_view prefix) { return line.substr(0, prefix.size()) == prefix; }

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string_view::npos) e = text.size();
    out.emplace_back(text.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

std::string constraint_text(const engine::GroundedTask& task) {
  return translators::render_constraint_statement(task.domain(), &task.task());
}

Values program_values(const engine::GroundedTask& task) {
  const auto& t = task.task();
  std::vector<std::string> ops, objects, typed, init;
  for (const auto& s : task.domain().schemas()) {
    ops.push_back(domain::to_lower(s.name));
  }
  for (const auto& o : t.objects()) {
    objects.push_back("'" + o.name + "'");
    typed.push_back(fmt::format("{} ({})", o.name, task.domain().type(o.type).name));
  }
  for (const auto& a : t.init()) init.push_back(t.to_string(a));
  std::string directive = t.directive().empty() ? t.name() : t.directive();
  return {{"operations", fmt::format("{}", fmt::join(ops, ", "))},
          {"objects", fmt::format("{}", fmt::join(objects, ", "))},
          {"typed_objects", fmt::format("{}", fmt::join(typed, ", "))},
          {"initial_state", fmt::format("{}", fmt::join(init, ", "))},
          {"task", directive},
          {"function", function_name(directive)}};
}

}  // namespace t2r::llm::detail
