cmake_minimum_required(VERSION 3.24)    # LINK_LIBRARY:WHOLE_ARCHIVE (libsrc/sph)
project(sphFoam VERSION 0.1.0 LANGUAGES CXX)

# Release unless asked otherwise: users run this, they do not debug it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra)
# The pair loops are written for the vectoriser (docs/benchmarks.md,
# "The vectorised loops"): sqrt must not set errno, and the machine's own
# vector width (AVX2/AVX-512 gathers) is what makes them pay. A binary
# built with SPH_NATIVE runs only on CPUs like the one that built it; turn
# it off to build for another machine.
add_compile_options(-fno-math-errno)
option(SPH_NATIVE "Build for the vector instructions of this machine (-march=native)" ON)
if(SPH_NATIVE)
    add_compile_options(-march=native)
endif()
option(SPH_WERROR "Treat warnings as errors" OFF)
if(SPH_WERROR)
    add_compile_options(-Werror)
endif()

# Executables land in one place so etc/RunFunctions finds them without PATH edits.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED)
# VTK comes from Debian's paraview-dev (ParaView's own VTK): Debian 12's
# libvtk9-dev pulls python3-vtk9, which conflicts with python3-paraview, and
# pvpython is needed for the ParaView checks and the tutorials' pictures.
file(GLOB paraviewVtkDirs /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/vtk)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML
    PATHS ${paraviewVtkDirs})
message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")

include(cmake/version.cmake)

add_subdirectory(libsrc)
add_subdirectory(applications)
# After applications/: it installs their executables.
include(cmake/install.cmake)

option(SPH_BUILD_TESTS "Build the test suite" ON)
if(SPH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
