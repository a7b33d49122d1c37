#include "t2r/llm/prompt_template.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "prompt_text.hpp"
#include "t2r/llm/error_codes.hpp"

namespace t2r::llm {

const std::vector<std::string>& PromptLibrary::template_names() {
  static const std::vector<std::string> names = {"problem_statement",
                                                 "output_three_hop",
                                                 "output_one_step",
                                                 "output_answer_only",
                                                 "output_no_consequence",
                                                 "output_no_adjust",
                                                 "output_no_cause_consequence",
                                                 "constraint_header",
                                                 "constraint_rule",
                                                 "demos_header",
                                                 "replanning_query",
                                                 "repair",
                                                 "offline_planner",
                                                 "innermono",
                                                 "innermono_scene",
                                                 "progprompt",
                                                 "progprompt_assert",
                                                 "cape",
                                                 "cape_errors",
                                                 "cape_error",
                                                 "tot_propose",
                                                 "tot_vote",
                                                 "step_failed",
                                                 "plan_finished"};
  return names;
}

std::string default_prompts_dir() {
  if (const char* env = std::getenv("T2R_PROMPTS_DIR"); env && *env) return env;
  return T2R_DEFAULT_PROMPTS_DIR;
}

namespace {

bool read_file(const std::filesystem::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

}  // namespace

domain::Expected<PromptLibrary> PromptLibrary::load(const std::string& dir_arg) {
  PromptLibrary lib;
  lib.m_dir = dir_arg.empty() ? default_prompts_dir() : dir_arg;
  domain::Diagnostics ds;
  std::filesystem::path dir(lib.m_dir);
  for (const auto& name : template_names()) {
    std::string text;
    auto path = dir / (name + ".txt");
    if (!read_file(path, text)) {
      ds.error(codes::prompt_unreadable, fmt::format("prompt template '{}' cannot be read", path.string()))
          .note("set --prompts DIR or T2R_PROMPTS_DIR to a directory holding the templates (tasks/prompts/)");
      continue;
    }
    lib.m_templates.emplace(name, detail::trim_end(std::move(text)));
  }
  std::error_code ec;
  std::vector<std::filesystem::path> demo_files;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "demos", ec)) {
    if (entry.path().extension() == ".txt") demo_files.push_back(entry.path());
  }
  std::sort(demo_files.begin(), demo_files.end());
  for (const auto& p : demo_files) {
    std::string text;
    if (!read_file(p, text)) {
      ds.error(codes::prompt_unreadable, fmt::format("case demonstration '{}' cannot be read", p.string()));
      continue;
    }
    lib.m_demos.push_back({p.stem().string(), detail::trim_end(std::move(text))});
  }
  if (ds.has_errors()) return ds;
  return lib;
}

const std::string& PromptLibrary::get(std::string_view name) const {
  auto it = m_templates.find(name);
  static const std::string empty;
  return it == m_templates.end() ? empty : it->second;
}

std::string fill(std::string_view tmpl, const Values& values) {
  std::string out;
  out.reserve(tmpl.size() + 256);
  std::size_t i = 0;
  while (i < tmpl.size()) {
    std::size_t open = tmpl.find("{{", i);
    if (open == std::string_view::npos) {
      out.append(tmpl.substr(i));
      break;
    }
    std::size_t close = tmpl.find("}}", open + 2);
    if (close == std::string_view::npos) {
      out.append(tmpl.substr(i));
      break;
    }
    out.append(tmpl.substr(i, open - i));
    std::string_view key = tmpl.substr(open + 2, close - open - 2);
    auto it = std::find_if(values.begin(), values.end(), [&](const auto& kv) { return kv.first == key; });
    if (it == values.end()) {
      out.append(tmpl.substr(open, close + 2 - open));
    } else {
      out.append(it->second);
    }
    i = close + 2;
  }
  return out;
}

std::vector<std::string> unfilled_placeholders(std::string_view tmpl, const Values& values) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while ((i = tmpl.find("{{", i)) != std::string_view::npos) {
    std::size_t close = tmpl.find("}}", i + 2);
    if (close == std::string_view::npos) break;
    std::string key(tmpl.substr(i + 2, close - i - 2));
    if (std::none_of(values.begin(), values.end(), [&](const auto& kv) { return kv.first == key; })) out.push_back(key);
    i = close + 2;
  }
  return out;
}

}  // namespace t2r::llm
