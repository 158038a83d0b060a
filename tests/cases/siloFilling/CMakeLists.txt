# Case test of cases/siloFilling, the bin filled from a spout: its own
# Allrun -coarse (2 mm cells) for a short fill with Debian's
# /usr/bin/interFoam and build/lib/libgranularSegregation.so, then the log
# proof of muI and dqmomSegregation, the class-volume balance against the
# inflow and the fines under the inlet (silo_filling_test.py). Added from
# tests/cases/CMakeLists.txt, which defines SEG_TOP and SEG_PYTHON.
if(NOT DEFINED SEG_TOP)
    set(SEG_TOP "${PROJECT_SOURCE_DIR}")
endif()
if(NOT DEFINED SEG_PYTHON)
    set(SEG_PYTHON /usr/bin/python3)
endif()

add_test(NAME case.siloFilling
    COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
        "${CMAKE_CURRENT_SOURCE_DIR}/silo_filling_test.py"
        --top "${SEG_TOP}" --work "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(case.siloFilling PROPERTIES TIMEOUT 300 LABELS case)

# The slump test (silo_wedge_test.py): a packed 30 deg wedge, no feed, 2 mm
# cells, 1 s without the momentum predictor: it stops within [-1, +2] deg
# of atan(mu_s) and stays (< 0.5 deg from 0.75 to 1 s); about 60 s.
add_test(NAME case.siloFilling.wedge
    COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
        "${CMAKE_CURRENT_SOURCE_DIR}/silo_wedge_test.py"
        --top "${SEG_TOP}" --work "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(case.siloFilling.wedge PROPERTIES TIMEOUT 300 LABELS case)
