# Case tests of cases/chute (the paper's inclined chute): one coarse run
# (Allrun -coarse: 250 x 16 cells of 4 x 1.875 mm, 1 s, 2 ranks) shared by
# the checks through a ctest fixture. Debian's /usr/bin/interFoam with
# build/lib/libgranularSegregation.so; environment from scripts/foam-env.sh.
set(chute_work "${CMAKE_CURRENT_BINARY_DIR}/coarse")
set(chute_cmd bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
    "${CMAKE_CURRENT_SOURCE_DIR}/chute_test.py" --top "${SEG_TOP}" --work "${chute_work}"
    --np 2 --end 1)

add_test(NAME case.chute.coarse.run COMMAND ${chute_cmd} run)
set_tests_properties(case.chute.coarse.run PROPERTIES
    TIMEOUT 400 LABELS case PROCESSORS 2 FIXTURES_SETUP chuteCoarse)

# mu(I) in the log, solid volume balance, bounded alpha and U, a moving bed
add_test(NAME case.chute.coarse.flow COMMAND ${chute_cmd} flow)
set_tests_properties(case.chute.coarse.flow PROPERTIES
    TIMEOUT 60 LABELS case FIXTURES_REQUIRED chuteCoarse)

# The dqmomSegregation function object: executed every step, class volume
# balance, bounded weights and nodes, layers.dat and depth.dat. Enabled
# once the function object is part of the library (Make/files).
add_test(NAME case.chute.coarse.segregation COMMAND ${chute_cmd} segregation)
set_tests_properties(case.chute.coarse.segregation PROPERTIES
    TIMEOUT 60 LABELS case FIXTURES_REQUIRED chuteCoarse)

# The case copied out of the repository ('cp -r cases/chute $FOAM_RUN/')
# runs with scripts/foam-env.sh alone: bare blockMesh, makeReport.py's
# imports, a few steps of Allrun -coarse
add_test(NAME case.chute.copied COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
    "${CMAKE_CURRENT_SOURCE_DIR}/chute_test.py" --top "${SEG_TOP}"
    --work "${CMAKE_CURRENT_BINARY_DIR}/copied" copied)
set_tests_properties(case.chute.copied PROPERTIES TIMEOUT 300 LABELS case)
