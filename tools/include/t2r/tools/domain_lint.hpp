// Lint checks of a well-formed domain (and optionally tasks over it), behind `t2r domain check`.
//
// Overview: the parsers already reject what is wrong (unknown names, arities, types); the lint finds what is legal
// but almost certainly a modelling mistake. Warnings (W2xx) are advice; errors (E2xx) mean the model cannot work as
// written, e.g. a task whose goal can never hold. Codes are listed in docs/error-codes.md.
//
//   t2r::domain::Diagnostics ds = t2r::tools::lint_domain(*domain, {task});
//   bool broken = ds.has_errors();
#pragma once

#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::tools {

// W230 unused group, E231 operation declared for a group no parameter of its schema accepts, W232 schema never
// declared, W233 predicate never made true (checked only when tasks are given), W234 predicate never used,
// E235 goal literal that can never hold (from grounding), plus grounding's own limit errors.
domain::Diagnostics lint_domain(const domain::Domain& domain, const std::vector<domain::TaskPtr>& tasks);

}  // namespace t2r::tools
