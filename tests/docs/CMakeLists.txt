# Documentation tests (ctest -L docs): the docs say what the code does.
#   docs.reference        docs/reference/ equals a fresh scripts/make-reference.py,
#                         and lists every flag the parsers accept
#   docs.troubleshooting  every fatal message of lib/, core/, reduced1d/ has an
#                         entry in docs/troubleshooting.md, and no entry is stale
#   docs.runnable         the ```sh runnable blocks of README.md and docs/*.md run
#   docs.links            every relative link and anchor of README.md,
#                         CHANGELOG.md and docs/**/*.md resolves in the repository
#   docs.version          VERSION is what reduced1d, reduced1d-calibrate,
#                         granseg and the dqmomSegregation banner print
# Each takes seconds. The Python is Debian's, with python/ on PYTHONPATH
# from scripts/foam-env.sh.
set(docs_python /usr/bin/python3)
set(docs_env "source '${SEG_TOP}/scripts/foam-env.sh' && exec ${docs_python} \"$0\" \"$@\"")

add_test(NAME docs.troubleshooting
    COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/troubleshooting_test.py --top ${SEG_TOP})
set_tests_properties(docs.troubleshooting PROPERTIES TIMEOUT 60 LABELS docs)

add_test(NAME docs.links
    COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/links_test.py --top ${SEG_TOP})
set_tests_properties(docs.links PROPERTIES TIMEOUT 60 LABELS docs)

if(TARGET reduced1d AND TARGET reduced1d-calibrate)
    add_test(NAME docs.reference
        COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/reference_test.py --top ${SEG_TOP}
            --reduced1d $<TARGET_FILE:reduced1d> --calibrate $<TARGET_FILE:reduced1d-calibrate>)
    set_tests_properties(docs.reference PROPERTIES TIMEOUT 60 LABELS docs)

    add_test(NAME docs.runnable
        COMMAND bash -c "${docs_env}" ${CMAKE_CURRENT_SOURCE_DIR}/runnable_test.py
            --top ${SEG_TOP} --build ${PROJECT_BINARY_DIR})
    set_tests_properties(docs.runnable PROPERTIES TIMEOUT 300 LABELS docs)

    # the function object's banner needs the wmake library (one interFoam step)
    set(version_case "")
    if(NOT SEG_CASE_TESTS)
        set(version_case --no-case)
    endif()
    add_test(NAME docs.version
        COMMAND bash -c "${docs_env}" ${CMAKE_CURRENT_SOURCE_DIR}/version_test.py
            --top ${SEG_TOP} --reduced1d $<TARGET_FILE:reduced1d>
            --calibrate $<TARGET_FILE:reduced1d-calibrate>
            --work ${CMAKE_CURRENT_BINARY_DIR}/version ${version_case})
    set_tests_properties(docs.version PROPERTIES TIMEOUT 120 LABELS docs)
endif()
