# The physics core: plain C++11 + GSL, no OpenFOAM. Position-independent so
# that the same objects could be linked into shared libraries.
file(GLOB SEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segcore STATIC ${SEG_CORE_SOURCES})
set_target_properties(segcore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(segcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# GSL: the shared library, or its static archives for an executable with
# the property SEG_STATIC_EXECUTABLE (the statically linked reduced1d)
if(SEG_STATIC_LINK_OK)
    set(seg_static "$<BOOL:$<TARGET_PROPERTY:SEG_STATIC_EXECUTABLE>>")
    target_link_libraries(segcore PUBLIC "$<IF:${seg_static},${SEG_GSL_STATIC},GSL::gsl>"
                                         "$<${seg_static}:${SEG_GSLCBLAS_STATIC}>")
else()
    target_link_libraries(segcore PUBLIC GSL::gsl)
endif()
