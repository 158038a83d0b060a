# Unit tests of the Python package python/granseg (test_granseg.py), with
# foamDictionary from the OpenFOAM environment of scripts/foam-env.sh and
# reduced1d of this build as the writer of layers.csv.
set(python_test_reduced1d "")
if(TARGET reduced1d)
    set(python_test_reduced1d --reduced1d $<TARGET_FILE:reduced1d>)
endif()
add_test(NAME python.granseg
    COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec /usr/bin/python3 \"$0\" \"$@\""
        "${CMAKE_CURRENT_SOURCE_DIR}/test_granseg.py" ${python_test_reduced1d})
set_tests_properties(python.granseg PROPERTIES TIMEOUT 120 LABELS python)
