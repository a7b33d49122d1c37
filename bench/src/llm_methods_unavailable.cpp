// Used while the LLM planning methods are not part of the build (no definition of make_llm_method under llm/src):
// the registry then lists only the symbolic methods.
#include "t2r/bench/methods.hpp"

namespace t2r::bench {

std::vector<MethodInfo> llm_method_infos() { return {}; }

void prepare_llm_backends() {}

}  // namespace t2r::bench
