# reduced1d-bench: error against run time of reduced1d (benchmark.hpp),
# linked against the reduced1d library; the figure by plot.py.
add_executable(reduced1d-bench benchMain.cpp benchmark.cpp)
target_link_libraries(reduced1d-bench PRIVATE reduced1dlib reduced1dfigures)
target_compile_definitions(reduced1d-bench PRIVATE
    R1D_BENCH_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot.py"
    R1D_BENCH_OUT="${CMAKE_CURRENT_SOURCE_DIR}"
    R1D_BENCH_REDUCED1D="$<TARGET_FILE:reduced1d>")
add_dependencies(reduced1d-bench reduced1d)
