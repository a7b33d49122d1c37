#include "t2r/tools/task_domain.hpp"

#include <filesystem>
#include <sstream>

#include "t2r/translators/load.hpp"

namespace t2r::tools {

std::optional<std::string> domain_of_task(const std::string& task_path) {
  auto src = translators::read_source(task_path);  // a byte order mark is skipped as for every reader
  if (!src) return std::nullopt;
  std::istringstream in(src.value()->text());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key, name;
    words >> key >> name;
    if (key != "domain" || name.empty()) continue;
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(task_path).parent_path();
    for (const fs::path& candidate : {dir / ".." / "domains" / (name + ".t2r"), dir / (name + ".t2r")}) {
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
    }
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace t2r::tools
