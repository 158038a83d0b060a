# reduced1d-stability: the stability map of reduced1d's methods and time
# schemes on stiff and extreme inputs (stability.cpp), linked against the
# reduced1d library; table, result.md and figure by benchmark.py.
add_executable(reduced1d-stability stability.cpp)
target_link_libraries(reduced1d-stability PRIVATE reduced1dlib)
