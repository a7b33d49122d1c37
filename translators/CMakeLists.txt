add_library(t2r_translators INTERFACE
)
add_library(t2r::translators ALIAS t2r_translators)
target_include_directories(t2r_translators INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
