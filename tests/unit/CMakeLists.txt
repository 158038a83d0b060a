# Catch2 unit tests of the physics core (segcore). Every TEST_CASE is
# registered with ctest on its own (catch_discover_tests).
add_executable(segUnitTests
    main.cpp
    test_psd.cpp
    test_quadrature.cpp
    test_dqmom_sources.cpp
    test_muI.cpp
    test_segregation.cpp
    test_closures.cpp
    test_bagnold.cpp
    test_bad_input.cpp
    test_ranges.cpp
    test_dictionary.cpp
)
target_link_libraries(segUnitTests PRIVATE segcore Catch2::Catch2)
target_compile_definitions(segUnitTests PRIVATE
    SEG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    SEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEG_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")

if(EXISTS "${Catch2_DIR}/Catch.cmake")
    include("${Catch2_DIR}/Catch.cmake")
    catch_discover_tests(segUnitTests TEST_PREFIX "unit: ")
else()
    add_test(NAME unit COMMAND segUnitTests)
endif()

# No-allocation check of the DQMOM source solver: needs the static GSL so
# that GSL's own malloc calls can be wrapped and counted.
find_library(SEG_GSL_STATIC NAMES libgsl.a)
find_library(SEG_GSLCBLAS_STATIC NAMES libgslcblas.a)
if(SEG_GSL_STATIC AND SEG_GSLCBLAS_STATIC)
    add_executable(segNoAllocationTest test_no_allocation.cpp)
    target_include_directories(segNoAllocationTest PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
    # Link the core's objects, not segcore's interface (which brings the shared GSL).
    target_link_libraries(segNoAllocationTest PRIVATE
        $<TARGET_FILE:segcore> ${SEG_GSL_STATIC} ${SEG_GSLCBLAS_STATIC} m
        "-Wl,--wrap=malloc")
    add_dependencies(segNoAllocationTest segcore)
    add_test(NAME unit.dqmomSolveDoesNotAllocate COMMAND segNoAllocationTest)
else()
    message(STATUS "static GSL not found: DQMOM no-allocation test not built")
endif()
