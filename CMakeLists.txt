cmake_minimum_required(VERSION 3.16)
project(text2reaction VERSION 0.1.0 LANGUAGES CXX)

option(T2R_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(T2R_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(T2R_BENCHMARKS "Build the micro-benchmarks (perf/)" ON)
option(T2R_TESTS "Build tests" ON)
option(T2R_PYTHON "Build the Python module t2r (pybind11)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# One interface target carries the language standard and warnings for our code only.
add_library(t2r_options INTERFACE)
add_library(t2r::options ALIAS t2r_options)
target_compile_features(t2r_options INTERFACE cxx_std_20)
target_compile_options(t2r_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports -Wrestrict inside libstdc++ for `"text" + std::string(...)` at -O2 (GCC bug 105329, fixed in 13):
# a false positive in the standard library, not in our code, so it is off for that compiler only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(t2r_options INTERFACE -Wno-restrict)
endif()
if(T2R_SANITIZE)
  target_compile_options(t2r_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # The sanitizers' instrumentation makes GCC's -Wmaybe-uninitialized report libstdc++ internals (std::regex,
  # std::function) as uninitialized; the Release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(t2r_options INTERFACE -Wno-maybe-uninitialized)
  endif()
  target_link_options(t2r_options INTERFACE -fsanitize=address,undefined)
endif()
# The fuzz targets' sanitizers: ASan and UBSan by default; "undefined" alone runs the readers about three times as
# fast, for long runs whose corpus is then replayed on the ASan build (docs/testing.md, "Fuzzing").
set(T2R_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the libFuzzer targets")
if(T2R_FUZZ)
  # UBSan stops at its first report, so that libFuzzer records the input as a crash instead of printing and going on.
  target_compile_options(t2r_options INTERFACE -fsanitize=fuzzer-no-link,${T2R_FUZZ_SANITIZERS}
                                               -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(t2r_options INTERFACE -fsanitize=${T2R_FUZZ_SANITIZERS})
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CURL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

include(cmake/T2rHelpers.cmake)

add_subdirectory(domain)
add_subdirectory(translators)
add_subdirectory(engine)
add_subdirectory(llm)
add_subdirectory(bench)
add_subdirectory(tools)

if(T2R_BENCHMARKS)
  add_subdirectory(perf)
endif()
if(T2R_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
if(T2R_PYTHON)
  add_subdirectory(python)
endif()
if(T2R_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
