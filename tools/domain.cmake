# `t2r domain check|show|convert` and the domain lint behind `check`.
target_sources(t2r PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/cmd_domain.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/domain_lint.cpp
)
