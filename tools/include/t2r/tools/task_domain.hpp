// The domain file of a native task, when the user gives none: the task's `domain NAME` line names it, and NAME.t2r
// is looked for in the domains folder beside the task's folder (tasks/realworld/x.task -> tasks/domains/NAME.t2r),
// then next to the task. `t2r run` and `t2r scene --task` find it this way.
#pragma once

#include <optional>
#include <string>

namespace t2r::tools {

// The path of the domain (lexically normalised), or nullopt when the task does not read, has no `domain` line, or
// no such file exists; the caller then asks for --domain (a task that does not read is reported when it is loaded).
std::optional<std::string> domain_of_task(const std::string& task_path);

}  // namespace t2r::tools
