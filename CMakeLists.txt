cmake_minimum_required(VERSION 3.25)
project(ice_fdem VERSION 0.1.0 LANGUAGES C CXX)

# Three-dimensional combined finite-discrete element (FEM-DEM) toolkit for
# ice-structure interaction: libice (solver), librender (OSMesa renderer),
# apps (icemesh, icesim, icefl, icerender), tests, benchmarks.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ICE_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
option(ICE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ICE_BUILD_TESTS "Build the tests" ON)
option(ICE_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# ccache, when installed, shares compiled objects between build folders.
find_program(ICE_CCACHE ccache)
if(ICE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros ${ICE_CCACHE})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(ICE_NATIVE)
  add_compile_options(-march=native)
endif()
# No -ffast-math: results must be bit-identical for any thread count and
# across restarts, and NaN checks must work.
if(ICE_SANITIZE)
  # -O1: the sanitizers' own advice for usable speed (Eigen at -O0 makes the
  # physics tests 20x slower); debug info and assertions stay.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_subdirectory(libice)
add_subdirectory(librender)
add_subdirectory(apps)

if(ICE_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
