# The Python module `t2r` (docs/python.md): the package python/t2r/ (the API, its result types and t2r.Error) over
# the extension t2r._core (pybind11), built from the same libraries and tools/ sources as the command line. The
# package lands in ${CMAKE_CURRENT_BINARY_DIR} (build/python): `PYTHONPATH=build/python python3 -c "import t2r"`.
if(T2R_SANITIZE)
  # An ASan-instrumented extension only loads into a python that has libasan preloaded, and the interpreter's own
  # allocations then show up in the sanitizer's log; the sanitizer build checks the C++ front end and libraries only.
  message(STATUS "T2R_PYTHON: the Python module is not built with T2R_SANITIZE=ON (the Release build tests it)")
  return()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

# The extension links the folder libraries, which are static: a shared object needs them position-independent
# (-fPIC rather than GCC's default -fPIE, which only suits executables); the command line links the same objects.
set_target_properties(t2r_domain t2r_translators t2r_engine t2r_llm PROPERTIES POSITION_INDEPENDENT_CODE ON)

# NO_EXTRAS: no link-time optimization of the module (minutes of serial LTO for no measurable gain here).
pybind11_add_module(t2r_python MODULE NO_EXTRAS
  src/module.cpp
  src/questions.cpp
  # The tools/ sources the command line builds its answers with (listed for t2r in tools/CMakeLists.txt).
  ${PROJECT_SOURCE_DIR}/tools/src/flags.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/output.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/motion_flags.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/start_state.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/verdict_output.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/plan_check.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/plan_search.cpp
)
set_target_properties(t2r_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/t2r)
target_include_directories(t2r_python PRIVATE ${PROJECT_SOURCE_DIR}/tools/include)
target_link_libraries(t2r_python PRIVATE t2r::options t2r::domain t2r::translators t2r::engine t2r::llm fmt::fmt
                                         nlohmann_json::nlohmann_json)

foreach(file __init__.py _core.pyi py.typed)
  configure_file(t2r/${file} ${CMAKE_CURRENT_BINARY_DIR}/t2r/${file} COPYONLY)
endforeach()

if(T2R_TESTS)
  # The tests need pytest (Debian: python3-pytest, for /usr/bin/python3): a python found first on PATH (pyenv, a
  # venv) without it gives way to the system's, which loads the module as well (the same CPython minor version).
  set(test_python ${Python3_EXECUTABLE})
  execute_process(COMMAND ${test_python} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest AND EXISTS /usr/bin/python3)
    execute_process(COMMAND /usr/bin/python3 -c
                    "import sys, pytest; sys.exit(sys.version_info[:2] != (${Python3_VERSION_MAJOR}, ${Python3_VERSION_MINOR}))"
                    RESULT_VARIABLE no_system_pytest OUTPUT_QUIET ERROR_QUIET)
    if(NOT no_system_pytest)
      set(test_python /usr/bin/python3)
    endif()
  endif()
  add_test(NAME python COMMAND ${test_python} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};T2R_BIN=$<TARGET_FILE:t2r>;T2R_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
