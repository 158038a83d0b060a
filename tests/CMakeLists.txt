# Test suites run by ctest (./Alltest). Each folder registers its own tests.
set(suites unit python style robustness docs)
if(SEG_BUILD_REDUCED1D)
    list(APPEND suites reduced1d)
endif()
if(SEG_CASE_TESTS)
    list(APPEND suites cases)
endif()
list(APPEND suites dem)   # cases/demChute (LIGGGHTS) and granseg.dem
foreach(suite ${suites})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        add_subdirectory(${suite})
    endif()
endforeach()
