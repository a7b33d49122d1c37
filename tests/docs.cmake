# Every diagnostic code the sources emit is documented in docs/error-codes.md.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME docs_error_codes COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-error-codes.py
                                       ${PROJECT_SOURCE_DIR})
# The `$ t2r ...` examples in README.md and docs/ print what the pages show.
add_test(NAME docs_examples COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-doc-examples.py
                                    ${PROJECT_SOURCE_DIR} $<TARGET_FILE:t2r>)
# The heuristics of docs/planner.md and the methods of docs/benchmark.md are those of the code's tables.
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/doc_lists_test.cpp)
