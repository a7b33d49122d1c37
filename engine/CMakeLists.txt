# The engine: grounding, the successor function, validation and plan verification, the STRIPS planner, motion
# feasibility, reactive episodes and the learned baseline's policy.
t2r_folder_library(engine PUBLIC t2r::options t2r::domain PRIVATE fmt::fmt)
target_sources(t2r_engine PRIVATE
  # The grounded task, its states and the validator.
  src/grounded_task.cpp
  src/grounding.cpp
  src/state.cpp
  src/validator.cpp
  # Plan verification before execution (the verdict of `t2r validate`, `t2r llm parse` and LLM repair rounds).
  src/plan_verifier.cpp
  # Episodes: the executor, interferences, the Method interface.
  src/episode/executor.cpp
  src/episode/interference.cpp
  src/episode/method.cpp
  # The learned baseline's policy (training, scoring, roll-outs); the method that acts with it in episodes is the
  # benchmark's (bench/src/learned.cpp), since it observes the world through the baselines' own model.
  src/learned/policy.cpp
  # The STRIPS planner: state registry, successor generator, heuristics and searches.
  src/search/astar.cpp
  src/search/greedy.cpp
  src/search/heuristics.cpp
  src/search/landmarks.cpp
  src/search/lmcount.cpp
  src/search/lmcut.cpp
  src/search/relaxed_task.cpp
  src/search/search.cpp
  src/search/shorten_plan.cpp
  src/search/state_registry.cpp
  src/search/stubborn_sets.cpp
  src/search/successor_generator.cpp
  src/search/symmetry.cpp
  # Motion feasibility. OMPL is included by ompl_planner.cpp only and linked privately; scene_geometry.cpp holds the
  # collision shapes (Boost.Geometry, header-only) without it.
  src/motion/motion_checker.cpp
  src/motion/ompl_planner.cpp
  src/motion/scene_geometry.cpp
)
target_include_directories(t2r_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
# omplConfig.cmake appends the Boost libraries OMPL was built with as development .so paths (and `ode`), which need not
# exist where only the runtime libraries are installed; libompl.so pulls those in by itself. Keep what exists.
set(_t2r_ompl_libs)
foreach(_lib IN LISTS OMPL_LIBRARIES)
  if(EXISTS "${_lib}")
    list(APPEND _t2r_ompl_libs "${_lib}")
  endif()
endforeach()
target_link_libraries(t2r_engine PRIVATE ${_t2r_ompl_libs})
