cmake_minimum_required(VERSION 3.20)
project(deformplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Never add -march=native / -mavx*: Debian's Ceres is built for baseline x86-64 and Eigen's
# alignment ABI must match it (see README, "Build notes").

option(DEFORMPLAN_WITH_TETGEN
       "Link TetGen (AGPL-3+) for the conforming tetrahedralization path" ON)
option(DEFORMPLAN_BUILD_TESTS "Build the gtest suite" ON)
option(DEFORMPLAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Sanitizers for every target of this build folder (tools/sanitize.sh: address,undefined).
set(DEFORMPLAN_SANITIZE "" CACHE STRING
    "Comma-separated -fsanitize= list for every target, e.g. address,undefined; empty: none")
# libFuzzer targets for the file readers (test/fuzz; clang only, tools/fuzz.sh). Without it
# the same entry points are built with a corpus-replaying main() and run by ctest.
option(DEFORMPLAN_FUZZ "Build the test/fuzz targets with -fsanitize=fuzzer (clang)" OFF)
if(DEFORMPLAN_SANITIZE)
  add_compile_options(-fsanitize=${DEFORMPLAN_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DEFORMPLAN_SANITIZE})
endif()
if(DEFORMPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # Coverage for libFuzzer in every library.
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(glog 0.6 REQUIRED CONFIG)
find_package(gflags 2.2 REQUIRED CONFIG)
find_package(embree 3 REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(assimp 5.2 REQUIRED CONFIG)
find_package(Spectra 1.0 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(PNG REQUIRED)
# libtinygltf-dev: Debian builds tinygltf as a shared library with a CMake config.
find_package(TinyGLTF 2.7 REQUIRED CONFIG)

# Link the shared libceres.so instead of the static libceres.a Debian's config points at:
# 3.9 MB -> 30 KB per executable and faster links.
find_library(DEFORMPLAN_CERES_SHARED NAMES ceres)
if(DEFORMPLAN_CERES_SHARED)
  set_target_properties(Ceres::ceres PROPERTIES IMPORTED_LOCATION_RELEASE "${DEFORMPLAN_CERES_SHARED}")
endif()

if(NOT TARGET Embree::embree)
  add_library(Embree::embree INTERFACE IMPORTED)
  target_link_libraries(Embree::embree INTERFACE embree)
endif()

if(DEFORMPLAN_WITH_TETGEN)
  # libtet1.5-dev ships no CMake config or .pc file.
  find_path(TETGEN_INCLUDE_DIR tetgen.h)
  find_library(TETGEN_LIBRARY NAMES tet)
  if(TETGEN_INCLUDE_DIR AND TETGEN_LIBRARY)
    add_library(TetGen::tet UNKNOWN IMPORTED)
    set_target_properties(TetGen::tet PROPERTIES
      IMPORTED_LOCATION "${TETGEN_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
      INTERFACE_COMPILE_DEFINITIONS "TETLIBRARY")
    message(STATUS "deformplan: TetGen found (${TETGEN_LIBRARY}); binaries are AGPL-3+")
  else()
    message(WARNING "deformplan: TetGen not found; building without the conforming path")
    set(DEFORMPLAN_WITH_TETGEN OFF CACHE BOOL "" FORCE)
  endif()
endif()

# Warnings for the project's own code only; dependency headers are system includes.
add_library(deformplan_warnings INTERFACE)
target_compile_options(deformplan_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(residuals)
add_subdirectory(solvers)
add_subdirectory(tools)

if(DEFORMPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
  enable_testing()
  add_subdirectory(test)
endif()
add_subdirectory(test/fuzz)
if(DEFORMPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(test/benchmarks)
endif()
