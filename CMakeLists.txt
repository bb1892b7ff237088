cmake_minimum_required(VERSION 3.25)
project(autotelic VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(AUTOTELIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUTOTELIC_BENCH "Build the Google Benchmark programs in bench/" ON)
option(AUTOTELIC_TESTS "Build the GoogleTest suite in tests/" ON)
option(AUTOTELIC_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers, no tests)" OFF)

# Results must not depend on what the compiler fuses or reorders (CONTRIBUTING.md, Randomness).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)
if(AUTOTELIC_FUZZ)
  # The fuzz build skips file checksums (AUTOTELIC_FUZZING) everywhere, so nothing else is built with it.
  set(AUTOTELIC_SANITIZE ON)
  set(AUTOTELIC_TESTS OFF)
  set(AUTOTELIC_BENCH OFF)
  add_compile_definitions(AUTOTELIC_FUZZING)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(AUTOTELIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The Python bindings (python/): on by default where Debian's pybind11 is installed; the C++ build works without.
# Debian's interpreter, whose site packages hold pybind11 and numpy (README, Python).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# AUTO decides anew at every configure, so a build folder configured before pybind11 was installed builds the
# module once it is (an ON or OFF that CMake cached would outlive the install). scripts/configure passes AUTO.
set(AUTOTELIC_PYTHON AUTO CACHE STRING
    "Build the Python module autotelic (python/, needs pybind11): AUTO (where pybind11 is found), ON or OFF")
set_property(CACHE AUTOTELIC_PYTHON PROPERTY STRINGS AUTO ON OFF)
string(TOUPPER "${AUTOTELIC_PYTHON}" autotelic_python_choice)
set(autotelic_build_python OFF)
if(autotelic_python_choice STREQUAL "AUTO")
  if(pybind11_FOUND AND NOT AUTOTELIC_SANITIZE AND NOT AUTOTELIC_FUZZ)
    set(autotelic_build_python ON)
  endif()
elseif(AUTOTELIC_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "AUTOTELIC_PYTHON=ON needs pybind11 and Python's headers "
                        "(scripts/deps installs pybind11-dev python3-pybind11 python3-dev)")
  endif()
  set(autotelic_build_python ON)
endif()
message(STATUS "autotelic: the Python module is ${autotelic_build_python} (AUTOTELIC_PYTHON=${AUTOTELIC_PYTHON})")
if(autotelic_build_python)
  # The libraries are linked into a shared Python module; position-independent code changes no result.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)

execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE AUTOTELIC_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AUTOTELIC_GIT_COMMIT)
  set(AUTOTELIC_GIT_COMMIT "unknown")
endif()

add_subdirectory(src/autotelic/core)
add_subdirectory(src/autotelic/sim)
add_subdirectory(src/autotelic/learn)
add_subdirectory(src/autotelic/agent)
add_subdirectory(src/autotelic/experiment)
add_subdirectory(src/autotelic/io)
add_subdirectory(src/autotelic/view)
add_subdirectory(apps/autotelic)
if(autotelic_build_python)
  add_subdirectory(python)
endif()

if(AUTOTELIC_FUZZ)
  add_subdirectory(fuzz)
endif()
if(AUTOTELIC_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUTOTELIC_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
