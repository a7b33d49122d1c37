# Motion feasibility (issue 4). OMPL is included by ompl_planner.cpp only and linked privately; scene_geometry.cpp
# holds the collision shapes (Boost.Geometry, header-only) without it.
target_sources(t2r_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/motion/motion_checker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/motion/ompl_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/motion/scene_geometry.cpp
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
