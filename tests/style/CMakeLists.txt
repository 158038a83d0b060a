# Style checks (scripts/check-style.sh): shellcheck on the shell scripts,
# pycodestyle on the Python files, both found by discovery so that new
# files are checked without being listed here.
foreach(kind shell python)
    add_test(NAME style.${kind} COMMAND ${SEG_TOP}/scripts/check-style.sh ${kind})
    set_tests_properties(style.${kind} PROPERTIES TIMEOUT 120 LABELS style)
endforeach()
