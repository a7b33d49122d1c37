#include "t2r/llm/offline_prompt.hpp"

#include <cctype>
#include <string>

#include "prompt_text.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::llm {

std::string function_name(const std::string& directive) {
  std::string s;
  for (char c : directive) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      s.push_back(domain::to_lower(c));
    } else if (!s.empty() && s.back() != '_') {
      s.push_back('_');
    }
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "task_" + s;
  return s;
}

ChatRequest build_offline_request(const PromptLibrary& lib, const engine::GroundedTask& task) {
  ChatRequest req;
  req.messages = {{"user", fill(lib.get("offline_planner"), detail::program_values(task))}};
  return req;
}

}  // namespace t2r::llm
