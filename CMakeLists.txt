cmake_minimum_required(VERSION 3.22)
project(bifurc VERSION 0.1.0 LANGUAGES C CXX)

# Build settings: C++17, -O2 by default, ccache when present.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Unity build: each target's sources compile in batches of up to 8 per compiler run (the tests in
# one executable per folder, cmake/BifurcHelpers.cmake). Most of a file's compile time here is
# what its headers make it parse and instantiate (CLI11 2.1 alone is ~7 s per file; JSON, Eigen,
# OpenCV, yaml-cpp and GoogleTest ~2 s each), which a batch pays once: the cold build/ went from
# 698 s to 302 s on 2 cores (1322 to 560 CPU-s), and CI builds the project twice (build/,
# build-asan/). -DBIFURC_UNITY=OFF compiles file by file (faster after touching one file).
option(BIFURC_UNITY "Compile each target's sources in batches (unity build)" ON)
if(BIFURC_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
include(cmake/BifurcSanitizers.cmake)
# The Python module `bifurc` (tools/python/, docs/python.md): a shared object that links the
# project's static libraries, so they are compiled position-independent (-fPIC) when it is
# built. -fno-semantic-interposition keeps what -fPIE allowed (calls to the project's own
# functions inlined and not routed through the PLT): the executables run as fast as before and
# the bytes they write are the same (no floating-point flag changes).
# Off in the sanitizer build: an ASan/UBSan-built extension cannot load into Debian's
# uninstrumented /usr/bin/python3 (tests/tools/python/CMakeLists.txt registers the skip).
set(_bifurc_python_default ON)
if(BIFURC_SANITIZE)
  set(_bifurc_python_default OFF)
endif()
option(BIFURC_PYTHON "Build the Python module into build/python (pybind11; tools/python/)" ${_bifurc_python_default})
if(BIFURC_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

# Dependencies: Debian 12 packages only (see tools/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio dnn)
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

include(CTest)
include(cmake/BifurcHelpers.cmake)

add_subdirectory(pipeline)
add_subdirectory(phantoms)
add_subdirectory(sim)
add_subdirectory(tools)
# The benchmarks (bench/); off in the sanitizer build, which only runs the tests.
option(BIFURC_BENCH "Build the Google Benchmark programs of bench/" ON)
if(BIFURC_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
