// Prompt templates as editable files, and the Case Demonstrations.
//
// Overview: every text our planners send is a template file in tasks/prompts/ (or the directory given with
// --prompts / T2R_PROMPTS_DIR) with `{{name}}` placeholders, so users can change the wording without rebuilding.
// `PromptLibrary::load` reads all of them at once and reports every missing or unreadable file (E720). A placeholder
// the code does not fill stays visible as `{{name}}` (`unfilled_placeholders` lists them; the tests check that no
// built prompt has one). Case Demonstrations are the files in demos/, in file-name order.
//
//   auto lib = PromptLibrary::load();            // default directory
//   if (!lib) std::cerr << render(lib.diagnostics());
//   std::string p = fill(lib->get("problem_statement"), {{"domain", "kitchen"}});
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "t2r/domain/diagnostic.hpp"

namespace t2r::llm {

struct Demonstration {
  std::string name;  // file name without .txt
  std::string text;
};

class PromptLibrary {
 public:
  // Templates every planner may ask for; load() fails if one is missing.
  static const std::vector<std::string>& template_names();
  static domain::Expected<PromptLibrary> load(const std::string& dir = "");

  const std::string& get(std::string_view name) const;
  const std::vector<Demonstration>& demos() const { return m_demos; }
  const std::string& dir() const { return m_dir; }

 private:
  std::string m_dir;
  std::map<std::string, std::string, std::less<>> m_templates;
  std::vector<Demonstration> m_demos;
};

// $T2R_PROMPTS_DIR, else the tasks/prompts directory of the source tree this was built from.
std::string default_prompts_dir();

using Values = std::vector<std::pair<std::string, std::string>>;
// Replaces every `{{name}}`; a placeholder without a value is left visible as `{{name}}` and reported by
// unfilled_placeholders (tests run it over every template).
std::string fill(std::string_view tmpl, const Values& values);
std::vector<std::string> unfilled_placeholders(std::string_view tmpl, const Values& values);

}  // namespace t2r::llm
