# The bedload framework library (runtime, data, workflow, io) and the program.
set(BEDLOAD_FRAMEWORK_ABI 2)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bedload/version.hpp @ONLY)
# The git revision, taken at every build (not at configure time).
set(BEDLOAD_GIT_REVISION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(bedload_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${BEDLOAD_GIT_REVISION_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${BEDLOAD_GIT_REVISION_SOURCE}
  COMMENT "git revision")

find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(bedload_framework SHARED
  ${BEDLOAD_GIT_REVISION_SOURCE}
  src/core/diagnostics.cpp
  src/core/params.cpp
  src/core/component.cpp
  src/core/registry.cpp
  src/core/logging.cpp
  src/core/plugin_loader.cpp
  src/data/time_series.cpp
  src/data/particles.cpp
  src/data/profiles.cpp
  src/data/grid_1d.cpp
  src/data/drag_exchange.cpp
  src/data/fluid_profile.cpp
  src/dem/neighbour_list.cpp
  src/dem/column_integrals.cpp
  src/dem/engine.cpp
  src/io/output_store.cpp
  src/io/state_archive.cpp
  src/io/checkpoint.cpp
  src/io/process_lock.cpp
  src/io/disk_space.cpp
  src/workflow/yaml_values.cpp
  src/workflow/loader.cpp
  src/workflow/parameters.cpp
  src/workflow/physics.cpp
  src/workflow/expression.cpp
  src/workflow/components.cpp
  src/workflow/graph.cpp
  src/workflow/construct.cpp
  src/workflow/resolved.cpp
  src/runtime/simulation.cpp
  src/runtime/scene_estimate.cpp
  src/builtin/series_writer.cpp
  src/interfaces/drag_closure.cpp
  src/interfaces/contact_law.cpp
  src/interfaces/velocity_fluctuation.cpp)
add_dependencies(bedload_framework bedload_git_revision)
add_library(bedload::framework ALIAS bedload_framework)
set_target_properties(bedload_framework PROPERTIES OUTPUT_NAME bedload EXPORT_NAME framework)
target_include_directories(bedload_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(bedload_framework PUBLIC BOOST_DLL_USE_STD_FS)
if(BEDLOAD_NATIVE_ARCH)
  target_compile_options(bedload_framework PUBLIC -march=native)
endif()
# sqrt without errno (no code here reads errno): a loop that calls sqrt, such
# as the contact kernel's (pairwise_contact_law.hpp), vectorises only then. The
# values are the same; public, so that plugins built against the framework get it.
target_compile_options(bedload_framework PUBLIC -fno-math-errno)
target_link_libraries(bedload_framework
  PUBLIC Eigen3::Eigen yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt Boost::headers
         OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS}
  PRIVATE HDF5::HDF5)
bedload_set_warnings(bedload_framework)

add_executable(bedload app/main.cpp app/commands.cpp app/schema.cpp app/plugin_docs.cpp app/campaign.cpp app/campaign_estimate.cpp app/campaign_spec.cpp
                       app/campaign_slurm.cpp app/campaign_mpi.cpp app/case_pool.cpp
                       app/ensemble.cpp app/replicas.cpp)
target_link_libraries(bedload PRIVATE bedload_framework bedload::beds CLI11::CLI11)
if(BEDLOAD_HAVE_MPI)
  target_link_libraries(bedload PRIVATE MPI::MPI_C)
  # The C API only: no C++ bindings to link (OpenMPI, MPICH).
  target_compile_definitions(bedload PRIVATE BEDLOAD_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
set_target_properties(bedload PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
bedload_set_warnings(bedload)

install(TARGETS bedload_framework EXPORT bedloadTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bedload RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/bedload DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/bedload/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bedload)
