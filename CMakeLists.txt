# CMake build of the OpenFOAM-free parts: the physics core, reduced1d and
# the Catch2 tests. lib/ (the OpenFOAM library) is built by wmake (Make/).
cmake_minimum_required(VERSION 3.13)
project(granularSegregation CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(GSL REQUIRED)
find_package(Catch2 2 REQUIRED)

# Repository root, for tests that need the shipped data, cases and the wmake
# library in build/lib.
set(SEG_TOP ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Repository root")

enable_testing()

add_subdirectory(core)
option(SEG_BUILD_REDUCED1D "Build reduced1d and its tests" ON)
option(SEG_CASE_TESTS "Register the OpenFOAM case tests (need the wmake library)" ON)
if(SEG_BUILD_REDUCED1D AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reduced1d/CMakeLists.txt)
    add_subdirectory(reduced1d)
endif()
add_subdirectory(tests)
add_subdirectory(benchmarks)
