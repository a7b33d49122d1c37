# Motion feasibility (issue 4). OMPL is included by ompl_planner.cpp only and linked privately.
target_sources(t2r_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/motion/motion_checker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/motion/ompl_planner.cpp
)
target_include_directories(t2r_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
target_link_libraries(t2r_engine PRIVATE ${OMPL_LIBRARIES})
