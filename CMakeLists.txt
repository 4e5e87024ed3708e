# burdenFoam: the OpenFOAM-free part of the build (DEM core library and the
# unit tests) and the ctest registry of every test. The OpenFOAM solvers and
# utilities are built with wmake by ./Allwmake, which runs this first.
cmake_minimum_required(VERSION 3.16)
project(burdenFoam CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=x86-64-v2 -DNDEBUG")
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

add_subdirectory(src/dem)

enable_testing()
add_subdirectory(tests)
