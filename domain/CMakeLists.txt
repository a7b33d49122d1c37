add_library(t2r_domain STATIC
  src/diagnostic.cpp
  src/domain.cpp
  src/formula.cpp
  src/names.cpp
  src/source.cpp
  src/task.cpp
  src/text.cpp
)
add_library(t2r::domain ALIAS t2r_domain)
target_include_directories(t2r_domain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(t2r_domain PUBLIC t2r::options PRIVATE fmt::fmt)
