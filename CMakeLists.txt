# rockfrac: SPH laboratory for the dynamic failure of heterogeneous rock (2D plane stress).
#
#   cmake -S . -B build && cmake --build build -j2 && ctest --test-dir build
#
# Targets: rockfrac_engine (solver library, no GL), rockfrac_render (OSMesa/GL, PNG files and
# the whole-file write rule, no engine headers), rockfrac_app_lib + rockfrac (the executable),
# rockfrac_tests.
cmake_minimum_required(VERSION 3.25)
project(rockfrac VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROCKFRAC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROCKFRAC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKFRAC_X86_64_V3 "Compile for -march=x86-64-v3 (AVX2 + FMA); not portable to older CPUs" OFF)
option(ROCKFRAC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

include(cmake/RockfracSettings.cmake)

find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(app)

if(ROCKFRAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
