add_library(t2r_llm INTERFACE
)
add_library(t2r::llm ALIAS t2r_llm)
target_include_directories(t2r_llm INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
