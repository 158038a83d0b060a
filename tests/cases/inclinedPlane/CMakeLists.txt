# Case test of cases/inclinedPlane, the template open chute: its own Allrun
# (Debian's /usr/bin/interFoam with build/lib/libgranularSegregation.so,
# about 8 s of CPU), then the log proof of muI and dqmomSegregation, the
# volume balances of the solid, of each node's class volume and of alpha M1,
# fines sinking by a margin from reduced1d, the derived gravity and inflow,
# cases/chute/makeReport.py on the case, a restart's merged layer series,
# Allrun's start-up refusals and the surge stop. Added from
# tests/cases/CMakeLists.txt, which defines SEG_TOP and SEG_PYTHON.
if(NOT DEFINED SEG_TOP)
    set(SEG_TOP "${PROJECT_SOURCE_DIR}")
endif()
if(NOT DEFINED SEG_PYTHON)
    set(SEG_PYTHON /usr/bin/python3)
endif()

# The fines margin comes from reduced1d of this build; without it the test
# checks the sign only
set(inclined_plane_reduced1d "")
if(TARGET reduced1d)
    set(inclined_plane_reduced1d --reduced1d $<TARGET_FILE:reduced1d>)
endif()

add_test(NAME case.inclinedPlane
    COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
        "${CMAKE_CURRENT_SOURCE_DIR}/inclined_plane_test.py"
        --top "${SEG_TOP}" --work "${CMAKE_CURRENT_BINARY_DIR}/work"
        ${inclined_plane_reduced1d})
set_tests_properties(case.inclinedPlane PROPERTIES TIMEOUT 300 LABELS case)
