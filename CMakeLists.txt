cmake_minimum_required(VERSION 3.25)
project(bedload VERSION 0.1.0 LANGUAGES CXX C
        DESCRIPTION "Coupled fluid-DEM simulation of bedload transport")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BEDLOAD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(BEDLOAD_BUILD_TESTS "Build the test suite" ON)

# Build tree mirrors the install tree: bin/, lib/, lib/bedload/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(BEDLOAD_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/bedload/plugins)
set(CMAKE_INSTALL_LIBDIR lib CACHE PATH "Library folder (plugins go to <libdir>/bedload/plugins)")
include(GNUInstallDirs)
set(BEDLOAD_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/bedload/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(yaml-cpp 0.7 REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(BedloadWarnings)
include(BedloadPlugin)

add_subdirectory(framework)
add_subdirectory(plugins)

if(BEDLOAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(BedloadPackage)
