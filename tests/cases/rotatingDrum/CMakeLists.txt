# Case test of cases/rotatingDrum (drum_test.py): its own Allrun, serial,
# on a clean copy in this build folder. rolling: 1 s at 1 rev/s, a steady
# angle between atan(mu_s) and atan(mu_2), a flowing layer, the granular
# volume within 2 %, a granular bed pressure; about 65 s of one core.
# predictorUnstable: 0.5 s with the momentum predictor, whose bed pressure
# must be flagged by muI and granseg.drumstress; about 25 s. closedBox, closedBoxBounded:
# the square turned by rotatingWallVelocity (closed), 10 classes, 0.4 s:
# class volumes conserved to 1e-8 and 1e-10; about 20 s each. tiltHeld,
# tiltFlows: the drum at rest tilted by 5 and 35 deg, 0.5 s: held below
# its creep bound, flowing above it; about 15 s each. wallNoSource: the
# shipped drum with classes, restarted from one class: no grains enter
# through the wall; about 30 s. Added from
# tests/cases/CMakeLists.txt, which defines SEG_TOP and SEG_PYTHON.
if(NOT DEFINED SEG_TOP)
    set(SEG_TOP "${PROJECT_SOURCE_DIR}")
endif()
if(NOT DEFINED SEG_PYTHON)
    set(SEG_PYTHON /usr/bin/python3)
endif()

foreach(test rolling predictorUnstable tiltHeld tiltFlows closedBox closedBoxBounded wallNoSource
        classBalance)
    add_test(NAME case.rotatingDrum.${test}
        COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
            "${CMAKE_CURRENT_SOURCE_DIR}/drum_test.py"
            --top "${SEG_TOP}" --work "${CMAKE_CURRENT_BINARY_DIR}/work" ${test})
    set_tests_properties(case.rotatingDrum.${test} PROPERTIES TIMEOUT 300 LABELS case)
endforeach()

# The platform fact the drum's Cartesian mesh rests on: this OpenFOAM
# build's fvc::reconstruct is exact (to round-off) on axis-aligned cells of
# the x-y, x-z and y-z planes (the rotated squares are reported, not
# judged). cases/rotatingDrum/reconstructCheck/Allrun; about 15 s.
add_test(NAME case.rotatingDrum.reconstructCheck
    COMMAND "${SEG_TOP}/cases/rotatingDrum/reconstructCheck/Allrun"
        -out "${CMAKE_CURRENT_BINARY_DIR}/reconstructCheck")
set_tests_properties(case.rotatingDrum.reconstructCheck PROPERTIES TIMEOUT 120 LABELS case)
