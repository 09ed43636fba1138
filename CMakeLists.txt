# The OpenFOAM-free part of the project: the hardSphere physics core
# (header-only), its unit tests, and the standalone applications built on it.
# The OpenFOAM plugin is built by wmake (see Allwmake); the case tests that
# run it through the real solvers are registered here too, under CTest.
cmake_minimum_required(VERSION 3.16)
project(trajectoryCollision LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

# Eigen: its CMake package, or the folder Allwmake passes (EIGEN3_INCLUDE_DIR)
set(TC_EIGEN3_INCLUDE_DIR "" CACHE PATH "folder that holds Eigen/ (when Eigen has no CMake package)")
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
    if(TC_EIGEN3_INCLUDE_DIR AND EXISTS "${TC_EIGEN3_INCLUDE_DIR}/Eigen/Core")
        add_library(Eigen3::Eigen INTERFACE IMPORTED)
        set_target_properties(Eigen3::Eigen PROPERTIES
            INTERFACE_INCLUDE_DIRECTORIES "${TC_EIGEN3_INCLUDE_DIR}")
    else()
        message(FATAL_ERROR "Eigen 3.3 or later not found: install it (Debian: libeigen3-dev) or set EIGEN3_INCLUDE_DIR")
    endif()
endif()

add_library(hardSphere INTERFACE)
target_include_directories(hardSphere INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/hardSphere)
target_link_libraries(hardSphere INTERFACE Eigen3::Eigen)
target_compile_options(hardSphere INTERFACE -Wall -Wextra)

# The one exact reference (event-driven, no time step): applications/reference
add_library(hardSphereReferenceSolver INTERFACE)
target_include_directories(hardSphereReferenceSolver INTERFACE
    ${CMAKE_CURRENT_SOURCE_DIR}/applications/reference)
target_link_libraries(hardSphereReferenceSolver INTERFACE hardSphere)

enable_testing()
add_subdirectory(tests)
add_subdirectory(applications/reference)
add_subdirectory(applications/coreScene)

# Benchmarks (not tests): print figures for README
add_executable(coreBenchmark applications/benchmarks/coreBenchmark.cpp)
target_link_libraries(coreBenchmark PRIVATE hardSphere)
