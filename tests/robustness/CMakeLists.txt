# The robustness battery: bad and extreme inputs as a new user would try
# them, each asserting the exit status, that the message names the input,
# and that nothing was deleted or half-written (test_output_folders.py: the
# --out folders of reduced1d, reduced1d-calibrate and the Python tools).
if(TARGET reduced1d AND TARGET reduced1d-calibrate)
    add_test(NAME robustness.outputFolders
        COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec /usr/bin/python3 \"$0\" \"$@\""
            "${CMAKE_CURRENT_SOURCE_DIR}/test_output_folders.py"
            --reduced1d $<TARGET_FILE:reduced1d>
            --calibrate $<TARGET_FILE:reduced1d-calibrate>)
    set_tests_properties(robustness.outputFolders PROPERTIES TIMEOUT 300 LABELS robustness)
endif()
# The reliability issue's section 6: a table of bad and extreme reduced1d
# command lines (>= 300, each: exit status, one line naming the flag,
# nothing written) and the Python tools on binary, empty and endless files
# and bad numbers (one line, no traceback).
if(TARGET reduced1d)
    add_test(NAME robustness.reduced1dBattery
        COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec /usr/bin/python3 \"$0\" \"$@\""
            "${CMAKE_CURRENT_SOURCE_DIR}/test_reduced1d_battery.py"
            --reduced1d $<TARGET_FILE:reduced1d>)
    set_tests_properties(robustness.reduced1dBattery PROPERTIES TIMEOUT 120 LABELS robustness)
endif()
add_test(NAME robustness.pythonTools
    COMMAND bash -c "source '${SEG_TOP}/scripts/foam-env.sh' && exec /usr/bin/python3 \"$0\" \"$@\""
        "${CMAKE_CURRENT_SOURCE_DIR}/test_python_tools.py")
set_tests_properties(robustness.pythonTools PROPERTIES TIMEOUT 300 LABELS robustness)
