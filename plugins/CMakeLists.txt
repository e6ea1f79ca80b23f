# One folder per plugin: <kind>_<model>/, each built by bedload_add_plugin();
# bed_common/ is the bed scene the bed plugins share (a library, not a plugin).
add_subdirectory(bed_common)
set(BEDLOAD_PLUGINS
    averager_slices
    contact_hertz_mindlin
    contact_spring_dashpot
    post_bed_structure
    post_particle_snapshots
    post_predictive_model
    post_surface_diameter
    post_transport_rate
    drag_dallavalle
    drag_stokes
    fluctuation_random_walk
    stage_bedload_bed
    stage_binary_collision
    stage_dem
    stage_fluid_1d
    stage_fluid_forces
    stage_granular_bed
    stage_settling_sphere
    turbulence_mixing_length)
foreach(plugin ${BEDLOAD_PLUGINS})
  add_subdirectory(${plugin})
  install(TARGETS bedload_${plugin} LIBRARY DESTINATION ${BEDLOAD_PLUGIN_INSTALL_DIR})
endforeach()
