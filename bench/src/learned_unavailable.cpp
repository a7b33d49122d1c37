// Used only while the learned-policy component is not part of the build (bench/learned.cmake absent): `learned`
// then reports that it cannot run instead of silently scoring zero.
#include "t2r/bench/methods.hpp"

namespace t2r::bench {

domain::Expected<std::unique_ptr<engine::Method>> make_learned_method(const MethodContext&) {
  domain::Diagnostics ds;
  ds.error("E267", "method 'learned' is not available in this build (the learned baseline is not compiled in)");
  return ds;
}

}  // namespace t2r::bench
