cmake_minimum_required(VERSION 3.25)
project(wisp VERSION 0.1.0 DESCRIPTION "Particle-based (SPH) smoke simulator" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Rebuilds of unchanged sources come from ccache's cache (kept outside the
# build folders, so a fresh clone and every preset share it).
option(WISP_CCACHE "Compile through ccache when it is installed" ON)
find_program(WISP_CCACHE_PROGRAM ccache)
if(WISP_CCACHE AND WISP_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${WISP_CCACHE_PROGRAM})
endif()

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" WISP_TOP_LEVEL)
option(WISP_BUILD_TESTS "Build the test suite" ${WISP_TOP_LEVEL})
option(WISP_BUILD_BENCH "Build the Google Benchmark suite" ${WISP_TOP_LEVEL})
# The live OpenGL viewer (wisp view): GLFW, libepoxy and Dear ImGui.
option(WISP_BUILD_VIEWER "Build the live viewer" ON)
option(WISP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(WISP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WISP_TSAN "Build with ThreadSanitizer (clang and its OpenMP runtime)" OFF)
# The `wisp` Python module (python/, docs/python.md): built when pybind11, the
# Python headers and NumPy are found.
option(WISP_PYTHON "Build the wisp Python module" ON)
# Needs clang: instruments everything for coverage and builds fuzz/'s
# fuzz_<name> programs (scripts/fuzz.sh).
option(WISP_FUZZ "Build the libFuzzer targets" OFF)
# One run spread over processes and machines (`mpirun -np N wisp run`;
# src/mpi/, include/wisp/spread.h): built when Open MPI is found. Not in the
# sanitizer and fuzzing builds, which check the simulation in one process.
option(WISP_MPI "Build runs spread over processes with MPI" ON)
# Off by default: the default build runs on any x86-64 machine and gives the
# same frames on every run. With it, results still do not depend on the thread
# count (FMA contraction is turned off so that vectorised and scalar loop
# remainders round alike), but they may differ from a default build's.
option(WISP_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)

# Lets the pair loops run as vectors: sqrt without errno (wisp never reads
# it) and selects that may evaluate both sides (no code relies on floating
# point traps). Neither reorders arithmetic, so no result changes. No fused
# multiply-add either: the code compiled for AVX2 or AVX-512 beside the
# baseline (chosen at run time) must round as the baseline does.
add_compile_options(-fno-math-errno -fno-trapping-math -ffp-contract=off)

find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)  # checkpoints' checksum (its pieces combine)
# Debian ships OpenVDB's find module, not a package configuration file.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED COMPONENTS openvdb)
set(WISP_HAS_MPI OFF)
if(WISP_MPI AND NOT WISP_SANITIZE AND NOT WISP_TSAN AND NOT WISP_FUZZ)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(WISP_HAS_MPI ON)
  else()
    message(STATUS "wisp: Open MPI not found (libopenmpi-dev): runs are not spread over processes")
  endif()
endif()

add_library(wisp_warnings INTERFACE)
target_compile_options(wisp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${WISP_WARNINGS_AS_ERRORS}>:-Werror>)
if(WISP_NATIVE)
  target_compile_options(wisp_warnings INTERFACE -march=native -ffp-contract=off)
  target_compile_definitions(wisp_warnings INTERFACE WISP_NATIVE_BUILD=1)
endif()
if(WISP_SANITIZE)
  target_compile_options(wisp_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(wisp_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(WISP_TSAN)
  target_compile_options(wisp_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(wisp_warnings INTERFACE -fsanitize=thread)
endif()
if(WISP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WISP_FUZZ needs clang (CXX=clang++)")
  endif()
  target_compile_options(wisp_warnings INTERFACE -fsanitize=fuzzer-no-link)
  target_link_options(wisp_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src)
add_subdirectory(validation)
add_subdirectory(apps)

if(WISP_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WISP_BUILD_TESTS OR WISP_FUZZ)
  add_subdirectory(fuzz)
endif()
# After enable_testing(), so that its pytest files are ctest entries.
if(WISP_PYTHON)
  add_subdirectory(python)
endif()
if(WISP_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
