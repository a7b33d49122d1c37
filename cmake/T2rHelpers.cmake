# How the source folders build: one static library per folder, its public headers under include/, its sources listed
# in the folder's CMakeLists.txt (docs/architecture.md).

# t2r_folder_library(engine PUBLIC t2r::options t2r::domain PRIVATE fmt::fmt) defines t2r_engine and t2r::engine.
function(t2r_folder_library name)
  add_library(t2r_${name} STATIC)
  add_library(t2r::${name} ALIAS t2r_${name})
  target_include_directories(t2r_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(t2r_${name} ${ARGN})
endfunction()
