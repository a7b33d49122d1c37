# The STRIPS planner: state registry, successor generator, heuristics and searches.
target_sources(t2r_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/search/astar.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/greedy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/heuristics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/landmarks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/lmcount.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/lmcut.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/relaxed_task.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/search.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/shorten_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/state_registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/stubborn_sets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/successor_generator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/search/symmetry.cpp
)
