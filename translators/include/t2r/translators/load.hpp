// Loading domains, tasks and plans from files, whatever their language.
//
// Overview: the native language (.t2r domains, .task tasks) and PDDL are detected by content (a leading `(define`,
// after comments, is PDDL), so a user can pass either. All errors come back as diagnostics with file:line:column;
// an unreadable file is diagnostic E001.
//
//   auto p = load_problem("tasks/domains/kitchen.t2r", "tasks/kitchen/wash_lettuce.task");
//   if (!p) { std::cerr << render(p.diagnostics()); return 2; }
#pragma once

#include <string>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::translators {

enum class Language { Native, Pddl };

struct LoadedProblem {
  domain::DomainPtr domain;
  domain::TaskPtr task;
};

// Reads a whole file ("-" is standard input). E001 when it cannot be read, E002 when it is not text.
domain::Expected<domain::SourceFilePtr> read_source(const std::string& path);
// Native or PDDL: by extension (.pddl; .t2r, .task), otherwise by content (a leading `(` after blanks and `;`
// comments is PDDL).
Language detect_language(const domain::SourceFile& file);

domain::Expected<domain::DomainPtr> load_domain(const std::string& path);
domain::Expected<domain::TaskPtr> load_task(const std::string& path, const domain::DomainPtr& domain);
domain::Expected<LoadedProblem> load_problem(const std::string& domain_path, const std::string& problem_path);
// Reads and resolves a plan against the task (names to ids) in one go.
domain::Expected<Plan> load_plan(const std::string& path, const domain::Task& task,
                                 PlanFormat format = PlanFormat::Auto);
// The same into the compact form validation uses (read_compact_plan).
domain::Expected<CompactPlan> load_compact_plan(const std::string& path, const domain::Task& task,
                                                PlanFormat format = PlanFormat::Auto);

}  // namespace t2r::translators
