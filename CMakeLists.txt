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
# The contact kernel and the per-particle loops run about 15 % faster with this
# machine's vector units and fused multiply-add (tools/bench, alternated runs);
# turn it off for binaries that must run on other CPUs. Results then differ from
# a portable build in the last bits (a restart needs the same build anyway).
# The flag is a public option of bedload::framework, so plugins built against
# it (in or out of tree) get it too: it changes Eigen's alignment, which the
# plugin loader's ABI check compares.
option(BEDLOAD_NATIVE_ARCH "Compile for this machine's CPU (-march=native)" ON)
option(BEDLOAD_FUZZ "Build everything with ASan/UBSan and the libFuzzer target (clang; tests/fuzz/run_fuzz.sh)" OFF)
if(BEDLOAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BEDLOAD_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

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
# MPI is optional: with it, `mpirun -n K bedload campaign` spreads the cases over K ranks;
# without it, `bedload campaign` runs them on one machine.
option(BEDLOAD_WITH_MPI "Use MPI for campaigns when it is found" ON)
set(BEDLOAD_HAVE_MPI OFF)
if(BEDLOAD_WITH_MPI)
  find_package(MPI COMPONENTS C)
  set(BEDLOAD_HAVE_MPI ${MPI_C_FOUND})
endif()
message(STATUS "bedload: MPI campaigns ${BEDLOAD_HAVE_MPI}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(BedloadWarnings)
include(BedloadPlugin)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(tools/benchmarks)

if(BEDLOAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BEDLOAD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(BedloadPackage)
