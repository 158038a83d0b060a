# reduced1d: the standalone 1D chute solver (library + thin command line).
# The default PSD is found in the source tree through a compile
# definition; the plotting script and the python that runs it are the
# command line's only (the library computes and writes CSV files). Its
# benchmark is benchmarks/reduced1d.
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
    src/stagedOutput.cpp
    src/material.cpp
    src/fitFile.cpp
    src/commandLine.cpp)
target_include_directories(reduced1dlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# std::thread: reduced1d-calibrate runs the Jacobian's columns at once
find_package(Threads REQUIRED)
target_link_libraries(reduced1dlib PUBLIC segcore Threads::Threads)
target_compile_definitions(reduced1dlib PUBLIC
    R1D_DEFAULT_PSD="${PROJECT_SOURCE_DIR}/data/seed_psd_10class.csv"
    R1D_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")

# Figures of the command-line programs (reduced1d, reduced1d-bench)
add_library(reduced1dfigures STATIC src/figures.cpp)
target_include_directories(reduced1dfigures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(reduced1dfigures PUBLIC R1D_PYTHON="/usr/bin/python3")

add_executable(reduced1d src/main.cpp)
target_link_libraries(reduced1d PRIVATE reduced1dlib reduced1dfigures)
if(SEG_STATIC_LINK_OK)
    # a steady run's whole process 12 -> 5 ms (top-level CMakeLists.txt)
    set_target_properties(reduced1d PROPERTIES SEG_STATIC_EXECUTABLE ON)
    target_link_options(reduced1d PRIVATE -static)
endif()
target_compile_definitions(reduced1d PRIVATE
    R1D_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_reduced1d.py"
    SEG_VERSION="${SEG_VERSION}")

add_executable(reduced1d-calibrate src/calibrateMain.cpp)
target_link_libraries(reduced1d-calibrate PRIVATE reduced1dlib reduced1dfigures)
target_compile_definitions(reduced1d-calibrate PRIVATE
    R1D_CALIBRATION_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/python/granseg/calibration_plots.py"
    SEG_VERSION="${SEG_VERSION}")
