# The DEM core: plain C++17 + Eigen, no OpenFOAM.
file(GLOB demSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(burdenDEM SHARED ${demSources})
set_source_files_properties(${demSources} PROPERTIES LANGUAGE CXX)
target_include_directories(burdenDEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(burdenDEM PUBLIC Eigen3::Eigen ZLIB::ZLIB)
install(TARGETS burdenDEM LIBRARY DESTINATION lib)
# The contact kernel's loop goes into SIMD lanes only with these, and gives
# the same numbers on every processor (the file's header says why).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/PairContactBlock.C
    PROPERTIES COMPILE_OPTIONS
    "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
