// Parsers of the native domain language (.t2r) and task language (.task); the grammar is docs/language.md.
//
// Overview: the domain language is the paper's Constraint Statement made executable. Its group lines
// `Fruit = {Apple, Pear}` and operation declarations `Fruit(Pick, Slice)` parse exactly as written; typed predicates
// and operation schemas follow. A task names its objects, initial state, goal, directive and scheduled interferences.
// Both parsers return every diagnostic they find (syntax errors first; model errors only when the syntax is sound),
// each pointing into the file with a stable code, and never throw on bad input.
//
//   auto file = t2r::domain::make_source("kitchen.t2r", text);
//   t2r::domain::Expected<t2r::domain::DomainPtr> d = t2r::translators::parse_native_domain(file);
//   if (!d) std::cerr << t2r::domain::render(d.diagnostics());
//   auto task = t2r::translators::parse_native_task(t2r::domain::make_source("wash.task", task_text), d.value());
#pragma once

#include <string>
#include <string_view>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators {

domain::Expected<domain::DomainPtr> parse_native_domain(const domain::SourceFilePtr& file);
domain::Expected<domain::TaskPtr> parse_native_task(const domain::SourceFilePtr& file, const domain::DomainPtr& domain);

// The category a task object's name implies: the name without a trailing `_<digits>` (`Apple_2` -> `Apple`).
std::string_view implied_category(std::string_view object_name);

// Words that have a meaning in the languages where a name could stand (`not`, `and`, `forall`, `when`); they cannot
// be names at all. Line keywords (`predicate`, `init`, `at`, ...) are names everywhere else.
bool is_reserved_word(std::string_view word);
// Keywords that open a line in a domain or task file. A zero-arity predicate spelled like one must be written with
// parentheses (`goal()`) at the start of a line; the printer does so.
bool is_line_keyword(std::string_view word);

}  // namespace t2r::translators
