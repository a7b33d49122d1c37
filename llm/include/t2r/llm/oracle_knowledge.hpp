// What the oracle knows besides the prompt: the shipped domains, tasks and scenes, and how it turns a prompt's words
// into a belief about the world.
//
// Overview: the oracle (oracle_backend.hpp) may use the prompt text and the project's task files, nothing else. It
// finds the task by the directive the prompt names (several tasks with one directive are told apart by the objects
// the prompt lists and the facts it states) and takes that task's initial scene as known — every method sees the same
// scene at the start. From then on it knows only what the words say (`understand`):
//   - the facts at the start a program prompt lists, or the scene an Inner Monologue / assert prompt describes;
//   - the executed steps of the Process (or CAPE's steps so far) with their effects; a step marked "(failed)" changed
//     nothing; a step that succeeded although the belief said it could not, did — its preconditions held;
//   - each change sentence of the Change line that is one of the task's own interference sentences (or "X is now
//     true/false."), applied as that interference's edits; a sentence it does not know changes nothing;
//   - failure feedback ("... X does not hold", "... Door1 is closed", CAPE's error sentences read back through
//     tasks/prompts/cape_errors.txt): the literal is taken as the truth now;
//   - the verdict of each repair round: a false precondition at step k or an unmet goal literal of its own rejected
//     plan is false now too, when no earlier step of that plan changes its atom.
// What the text does not say did not happen.
//
//   auto k = OracleKnowledge::load({});                    // the shipped tasks/ directory
//   PromptReading r = read_prompt(request.messages);
//   Understanding u = k->understand(r);
//   if (!u.task) answer(u.problem); else plan from u.context.state ...
//
// Thread-safe after load: `understand` only reads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/scene.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/llm/oracle_reading.hpp"
#include "t2r/llm/prompt_context.hpp"
#include "t2r/llm/prompt_template.hpp"

namespace t2r::llm {

struct KnownTask {
  std::string path;
  domain::TaskPtr task;                                  // with all its interferences
  std::shared_ptr<const engine::GroundedTask> grounded;  // every interference atom may change
  std::shared_ptr<const domain::Scene> scene;            // null without one
};

struct KnowledgeSource {
  std::string domain_path;
  std::string task_path;
};

// The oracle's reading of one prompt: the task it is about and what it believes (PromptContext), or why not.
struct Understanding {
  const KnownTask* task = nullptr;  // null: `problem` says why the oracle cannot answer
  std::string problem;
  PromptContext context;
};

class OracleKnowledge {
 public:
  // The native tasks under `tasks_dir` (default: the source tree's tasks/), each with the domain its `domain NAME`
  // line names (domains/NAME.t2r) and the scene scenes/NAME.json when there is one, plus `extra` (e.g. the task of
  // `t2r run`, a user's suite) and `in_memory` tasks (an API user's); those come first when a directive is shared.
  // Files that do not load are skipped (the run that uses them reports their errors). Errors only when the prompt
  // templates cannot be read.
  static domain::Expected<std::shared_ptr<const OracleKnowledge>> load(
      const std::string& tasks_dir, const std::vector<KnowledgeSource>& extra,
      const std::vector<domain::TaskPtr>& in_memory = {});

  Understanding understand(const PromptReading& reading) const;
  const std::vector<KnownTask>& tasks() const { return m_tasks; }

 private:
  std::vector<KnownTask> m_tasks;
  PromptLibrary m_lib;  // the shipped templates (CAPE's error sentences)
};

// $T2R_TASKS_DIR, else the tasks directory of the source tree this was built from.
std::string default_tasks_dir();

}  // namespace t2r::llm
