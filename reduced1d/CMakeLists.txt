# reduced1d: the standalone 1D chute solver (library + thin command line)
# and its benchmark. The default PSD and the plotting script are found in
# the source tree through compile definitions.
add_library(reduced1dlib STATIC
    src/grid.cpp
    src/model.cpp
    src/population.cpp
    src/faceFlux.cpp
    src/csvTable.cpp
    src/kinematics.cpp
    src/startupFlow.cpp
    src/flowField.cpp
    src/calibration.cpp
    src/calibrateCommand.cpp
    src/transientSolver.cpp
    src/steadySolver.cpp
    src/layers.cpp
    src/prediction.cpp
    src/output.cpp
    src/commandLine.cpp
    src/benchmark.cpp)
target_include_directories(reduced1dlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(reduced1dlib PUBLIC segcore)

set(R1D_DEFINITIONS
    R1D_DEFAULT_PSD="${PROJECT_SOURCE_DIR}/data/seed_psd_10class.csv"
    R1D_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_reduced1d.py"
    R1D_BENCH_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_benchmark.py"
    R1D_CALIBRATION_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/python/granseg/calibration_plots.py"
    R1D_PYTHON="/usr/bin/python3")
target_compile_definitions(reduced1dlib PUBLIC ${R1D_DEFINITIONS})

add_executable(reduced1d src/main.cpp)
target_link_libraries(reduced1d PRIVATE reduced1dlib)


add_executable(reduced1d-calibrate src/calibrateMain.cpp)
target_link_libraries(reduced1d-calibrate PRIVATE reduced1dlib)

add_executable(reduced1d-bench src/benchMain.cpp)
target_link_libraries(reduced1d-bench PRIVATE reduced1dlib)
