cmake_minimum_required(VERSION 3.18)
project(PowderDPM LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Reproducibility: no fast-math, and no fused multiply-add contraction, so that the serial and the
# threaded force sums round identically.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)

# Layers, lowest first (docs/architecture.md; scripts/check_layers.py enforces them).
add_subdirectory(Base)
add_subdirectory(Species)
add_subdirectory(Walls)
add_subdirectory(IO)
add_subdirectory(Boundaries)
add_subdirectory(Kernel)
add_subdirectory(Analysis)

# A new experiment is one .cpp and one line: dpm_add_driver(MyExperiment MyExperiment.cpp)
function(dpm_add_driver NAME)
  add_executable(${NAME} ${ARGN})
  target_link_libraries(${NAME} PRIVATE dpm_kernel dpm_analysis)
endfunction()

add_subdirectory(Drivers)
add_subdirectory(Study)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(Tests)
endif()
