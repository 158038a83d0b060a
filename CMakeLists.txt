# CMake build of the OpenFOAM-free parts: the physics core, reduced1d and
# the Catch2 tests. lib/ (the OpenFOAM library) is built by wmake (Make/).
cmake_minimum_required(VERSION 3.13)
# The release, in one place: the top-level VERSION file (CHANGELOG.md),
# printed by reduced1d --version and reduced1d-calibrate --version.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" SEG_VERSION LIMIT_COUNT 1)
if(NOT SEG_VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
    message(FATAL_ERROR "VERSION: '${SEG_VERSION}', expected MAJOR.MINOR.PATCH")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS VERSION)
project(granularSegregation VERSION ${SEG_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(GSL REQUIRED)

# The reduced1d command linked statically: its run is milliseconds, and
# dynamic loading (mapping and relocating libstdc++, GSL, libm) took 60 % of
# a steady run's 12 ms CPU (benchmarks/reduced1d, process table). Needs the
# static libraries of Debian's -dev packages (libc6-dev, libstdc++-dev,
# libgsl-dev); without them reduced1d is linked dynamically, with a note.
option(SEG_STATIC_REDUCED1D "Link the reduced1d command statically (faster process start)" ON)
set(SEG_STATIC_LINK_OK OFF)
if(SEG_STATIC_REDUCED1D)
    find_library(SEG_GSL_STATIC NAMES libgsl.a)
    find_library(SEG_GSLCBLAS_STATIC NAMES libgslcblas.a)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_LINK_OPTIONS -static)
    check_cxx_source_compiles("#include <iostream>\nint main() { std::cout << 1.5 << std::endl; }"
                              SEG_CAN_LINK_STATIC)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    if(SEG_GSL_STATIC AND SEG_GSLCBLAS_STATIC AND SEG_CAN_LINK_STATIC)
        set(SEG_STATIC_LINK_OK ON)
    else()
        message(STATUS "reduced1d linked dynamically: no static libgsl.a, libgslcblas.a or libc.a/libstdc++.a "
                       "(process start about 12 ms instead of 5)")
    endif()
endif()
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
