# Scenes (issue 4): the JSON reader and the SVG renderer. Boost.Geometry is header-only.
target_sources(t2r_translators PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/scene_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/scene_svg.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/scene_svg_parts.cpp
)
target_include_directories(t2r_translators SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
