# OpenFOAM case tests: each runs Debian's /usr/bin/interFoam on a copy of a
# case (in this build folder) with build/lib/libgranularSegregation.so,
# which ./Allwmake builds before ctest runs. The OpenFOAM environment comes
# from scripts/foam-env.sh of the repository (SEG_TOP).
set(SEG_TOP "${PROJECT_SOURCE_DIR}" CACHE PATH "Repository root (cases, scripts, build/lib)")
set(SEG_PYTHON /usr/bin/python3)   # Debian's, with numpy; not the pyenv one

# seg_case_test(name args...): run periodic_chute_test.py in its own folder
function(seg_case_test name)
    set(work "${CMAKE_CURRENT_BINARY_DIR}/${name}")
    add_test(NAME case.${name}
        COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
            "${CMAKE_CURRENT_SOURCE_DIR}/periodic_chute_test.py"
            --top "${SEG_TOP}" --work "${work}" ${ARGN})
    set_tests_properties(case.${name} PROPERTIES TIMEOUT 300 LABELS case)
endfunction()

# Steady Bagnold state (RMS error <= 2 % of the surface speed, mu = tan
# theta in the bulk, linear p_g, proof of model and fvOption in the log)
seg_case_test(periodicChute.paper steady --set paper)
seg_case_test(periodicChute.glassBeads steady --set glassBeads)
seg_case_test(periodicChute.paperBarkerGray steady --set paperBarkerGray)
seg_case_test(periodicChute.paperParallel steady --set paper --parallel)
# The mean diameter field (as the DQMOM function object publishes it) is used
seg_case_test(periodicChute.meanDiameterField steady --set paper --mean-diameter-field)
# The coupled case (mu(I) fed by dMean) restarts bit for bit
seg_case_test(periodicChute.restart restart)

# Bad dictionaries: a FatalIOError naming the entry
foreach(variant mu2BelowMuS missingD negativeRhoP unknownLaw gNotNormal thetaNotG)
    seg_case_test(periodicChute.bad.${variant} bad --variant ${variant})
endforeach()

# The shipped cases' 'uncorrected' schemes need an orthogonal mesh
# (checkMesh non-orthogonality 0) and come with the grad(U) cache
add_test(NAME case.shippedSchemes
    COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec '${SEG_PYTHON}' \"$0\" \"$@\""
        "${CMAKE_CURRENT_SOURCE_DIR}/shipped_schemes_test.py"
        --work "${CMAKE_CURRENT_BINARY_DIR}/shippedSchemes")
set_tests_properties(case.shippedSchemes PROPERTIES TIMEOUT 120 LABELS case)

# Further case suites, each in its own folder
foreach(suite chute dqmom inclinedPlane rotatingDrum siloFilling)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        add_subdirectory(${suite})
    endif()
endforeach()
