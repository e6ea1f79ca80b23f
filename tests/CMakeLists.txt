# Test suite. Labels: unit, verification, plugins, workflows, install (default CI);
# long checks get the label `slow` and run with `ctest -L slow`.
find_package(GTest REQUIRED)
include(GoogleTest)
set(BEDLOAD_PYTHON /usr/bin/python3)

# The test folders mirror the source: framework/<area>/ for the runtime,
# plugins/<plugin>/ for each plugin. Two executables carry the labels:
# bedload_tests (`unit`: behaviour, input handling, bookkeeping) and
# bedload_verification (`verification`: models against closed forms and
# conservation laws, with tolerances a perturbed model fails).
set(BEDLOAD_UNIT_TESTS
  framework/core/test_params.cpp
  framework/core/test_registry.cpp
  framework/core/test_plugin_loader.cpp
  framework/core/test_port_access.cpp
  framework/dem/test_touching_pairs.cpp
  framework/io/test_process_lock.cpp
  framework/workflow/test_workflow.cpp
  plugins/bed_common/test_regime_map.cpp
  plugins/post_transport_rate/test_transient.cpp
  plugins/post_transport_rate/test_mean_error.cpp
  plugins/post_transport_rate/test_averaging_window.cpp)
set(BEDLOAD_VERIFICATION_TESTS
  framework/data/test_grid_1d.cpp
  framework/dem/test_column_integrals.cpp
  framework/dem/test_dem_engine.cpp
  plugins/averager_slices/test_thread_sums.cpp
  plugins/contact_hertz_mindlin/test_hertz_mindlin.cpp
  plugins/contact_spring_dashpot/test_contact_kernel.cpp
  plugins/contact_spring_dashpot/test_dem_contacts.cpp
  plugins/drag_dallavalle/test_dallavalle_drag.cpp
  plugins/drag_stokes/test_stokes_drag.cpp
  plugins/fluctuation_random_walk/test_random_walk.cpp
  plugins/post_bed_structure/test_rough_bottom.cpp
  plugins/post_predictive_model/test_predictive_model.cpp
  plugins/post_surface_diameter/test_surface_diameter.cpp
  plugins/stage_bedload_bed/test_bed_preparation.cpp
  plugins/stage_dem/test_stability_limit.cpp
  plugins/stage_fluid_1d/test_fluid_1d.cpp
  plugins/stage_fluid_forces/test_coupling.cpp
  plugins/stage_settling_sphere/test_settling_sphere.cpp)

add_library(bedload_test_support STATIC support/temp_files.cpp support/dem_scenes.cpp support/collisions.cpp
                                        support/runs.cpp)
target_include_directories(bedload_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/plugins
                           ${PROJECT_SOURCE_DIR}/framework/app)
target_link_libraries(bedload_test_support PUBLIC bedload::framework GTest::gtest_main
  drag_dallavalle_objects drag_stokes_objects fluctuation_random_walk_objects stage_settling_sphere_objects test_nodes_objects
  contact_spring_dashpot_objects contact_hertz_mindlin_objects stage_dem_objects stage_binary_collision_objects stage_granular_bed_objects
  stage_fluid_1d_objects stage_fluid_forces_objects turbulence_mixing_length_objects averager_slices_objects
  stage_bedload_bed_objects post_surface_diameter_objects post_predictive_model_objects
  post_bed_structure_objects post_transport_rate_objects)
target_compile_definitions(bedload_test_support PUBLIC
  BEDLOAD_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_plugins"
  BEDLOAD_BUILD_PLUGIN_DIR="${BEDLOAD_PLUGIN_OUTPUT_DIRECTORY}")
bedload_set_warnings(bedload_test_support)

# One thread each unless a test asks for more (the DEM takes omp_get_max_threads()):
# two 2-thread tests side by side under ctest -j 2 oversubscribe the cores and
# OpenMP's spinning barriers then run them ten times slower.
function(bedload_add_test_executable name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bedload_test_support)
  bedload_set_warnings(${name})
  add_dependencies(${name} bedload_test_nodes bedload_abi_mismatch bedload_duplicate_stokes bedload_drag_stokes)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()
bedload_add_test_executable(bedload_tests unit ${BEDLOAD_UNIT_TESTS})
bedload_add_test_executable(bedload_verification verification ${BEDLOAD_VERIFICATION_TESTS})

# Plugins built only for tests.
bedload_add_plugin(test_nodes SOURCES support/test_types.cpp ENTRY support/test_nodes_entry.cpp
                   OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
target_include_directories(test_nodes_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bedload_add_plugin(abi_mismatch SOURCES framework/core/loader_fixtures/test_plugin_types.cpp
                   ENTRY framework/core/loader_fixtures/abi_mismatch_entry.cpp
                   OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
bedload_add_plugin(duplicate_stokes SOURCES framework/core/loader_fixtures/duplicate_stokes.cpp
                   ENTRY framework/core/loader_fixtures/duplicate_stokes_entry.cpp
                   OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
target_include_directories(duplicate_stokes_objects PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(bedload_duplicate_stokes PRIVATE drag_stokes_objects)

set(BEDLOAD_EXE $<TARGET_FILE:bedload>)
add_test(NAME workflows.invalid_corpus
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_invalid.py ${BEDLOAD_EXE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/workflows/invalid ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
add_test(NAME workflows.swap_closure
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/swap_closure.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/settling_sphere.yaml)
add_test(NAME workflows.shipped_run_check
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_shipped.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME schemas.up_to_date
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_schemas.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/schemas ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.binary_collision
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_binary_collision.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/binary_collision.yaml)
add_test(NAME workflows.numeric_options
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_numeric_options.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.restitution_phases
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_restitution_phases.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/binary_collision.yaml)
add_test(NAME workflows.coupled_balance
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_coupled_balance.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/coupled_bed.yaml)
add_test(NAME workflows.additional_transport
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_additional_transport.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.campaign
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_campaign.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows ${CMAKE_CURRENT_SOURCE_DIR}/workflows/campaigns
                 "$<$<BOOL:${BEDLOAD_HAVE_MPI}>:${MPIEXEC_EXECUTABLE}>")
add_test(NAME workflows.restart
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_restart.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.damaged_files
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_damaged_files.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.physics
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_physics.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME plugins.docs_up_to_date
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_plugin_docs.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/plugins)
set_tests_properties(plugins.docs_up_to_date PROPERTIES LABELS plugins)
add_test(NAME workflows.branch
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_branch.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.reorder
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_reorder.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
add_test(NAME workflows.replicas
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_replicas.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows ${CMAKE_CURRENT_SOURCE_DIR}/workflows/campaigns)
add_test(NAME workflows.failures
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_failures.py ${BEDLOAD_EXE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/workflows/faults/fault_injection.yaml ${PROJECT_SOURCE_DIR}/workflows
                 ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
add_test(NAME workflows.locks
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_locks.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows ${CMAKE_CURRENT_SOURCE_DIR}/workflows/campaigns)
add_test(NAME workflows.disk_full
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_disk_full.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
set_tests_properties(workflows.disk_full PROPERTIES SKIP_RETURN_CODE 77)  # needs root to mount a tmpfs
add_test(NAME workflows.transport_rate
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_transport_rate.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/coupled_bed.yaml)
add_test(NAME workflows.monodisperse_time_step
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_time_step.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/monodisperse_reference.yaml)
set_tests_properties(workflows.invalid_corpus workflows.swap_closure workflows.shipped_run_check schemas.up_to_date
                     workflows.binary_collision workflows.restitution_phases workflows.numeric_options workflows.coupled_balance workflows.transport_rate
                     workflows.additional_transport workflows.campaign workflows.restart workflows.branch workflows.failures
                     workflows.monodisperse_time_step workflows.replicas workflows.physics workflows.locks
                     workflows.disk_full workflows.damaged_files PROPERTIES LABELS workflows)
# These run their cases on 2 threads (or 2 processes): ctest -j 2 gives them the machine.
set_tests_properties(workflows.coupled_balance workflows.campaign workflows.restart workflows.branch workflows.shipped_run_check
                     workflows.replicas workflows.locks PROPERTIES PROCESSORS 2)
# Slow checks: ctest --test-dir build -L slow
add_test(NAME slow.soak
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/soak_restart.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows)
set_tests_properties(slow.soak PROPERTIES LABELS slow PROCESSORS 2 TIMEOUT 14400)
add_test(NAME slow.dry_incline
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_dry_incline.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/dry_incline.yaml)
add_test(NAME slow.monodisperse_transport
         COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_monodisperse.py ${BEDLOAD_EXE}
                 ${PROJECT_SOURCE_DIR}/workflows/monodisperse_reference.yaml)
set_tests_properties(slow.dry_incline slow.monodisperse_transport PROPERTIES LABELS slow TIMEOUT 3600)
foreach(case size_ratio_4 theta_1_deep_bed n_large_layers_0.5 theta_0.1)
  add_test(NAME slow.hard.${case}
           COMMAND ${BEDLOAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflows/check_hard_cases.py ${BEDLOAD_EXE}
                   ${PROJECT_SOURCE_DIR}/workflows ${case})
  set_tests_properties(slow.hard.${case} PROPERTIES LABELS slow TIMEOUT 7200)
endforeach()
# The libFuzzer run on the workflow loader (its own clang build in build-fuzz/).
add_test(NAME slow.fuzz_workflow_loader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh)
set_tests_properties(slow.fuzz_workflow_loader PROPERTIES LABELS slow TIMEOUT 3600
                     ENVIRONMENT "FUZZ_BUILD=${CMAKE_BINARY_DIR}/../build-fuzz")
add_test(NAME install.out_of_tree_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/out_of_tree_plugin.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
set_tests_properties(install.out_of_tree_plugin PROPERTIES LABELS install TIMEOUT 900)
