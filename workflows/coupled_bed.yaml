# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# A small two-way coupled bed: four layers of 6 mm grains over a rough bottom
# of fixed 6 mm spheres in a 36 mm x 36 mm periodic box, on a 10 % slope,
# under a turbulent flow of depth h_w = 4.07 cm above the bed (theta = 0.45).
# The grains rain onto the bottom, the flow spins up and sets the top layers
# in motion. Paper's physics: spring-dashpot contacts at the rigid-grain
# stiffness, Dallavalle drag with Richardson-Zaki hindrance, buoyancy normal
# to the bed, Li & Sawamoto mixing length; the fluid is solved every 1e-2 s
# of DEM time in steps of 1e-5 s (the paper's set-up). The slices share the
# fluid grid, so all profiles (phi, vx, tau_p, u_fluid, drag_x, ...) sit on
# one axis /profiles/z and the momentum balance can be checked slice by slice.
format: bedload-workflow/1
name: coupled_bed
description: small two-way coupled bed of 6 mm grains under a turbulent flow
parameters:
  end_time: {default: 5.0, unit: s, doc: simulated time}
  average_start: {default: 3.0, unit: s, doc: start of the time averages}
  seed: {default: 1, unit: "1", doc: random seed of the bed}
physics: {gravity: 9.81, slope: 0.1, grain_density: 2500.0, fluid_density: 1000.0, fluid_viscosity: 1.0e-6}
plugins: [averager_slices, contact_spring_dashpot, drag_dallavalle, post_transport_rate, stage_dem, stage_fluid_1d, stage_fluid_forces,
          stage_granular_bed, turbulence_mixing_length]
components:
  contacts:
    kind: contact_law
    type: linear_spring_dashpot
    params: {restitution: 0.5, friction: 0.4, stiffness_rule: rigid_grain, stiffness_ratio: 1.0e4}
  drag:
    kind: drag_closure
    type: dallavalle_richardson_zaki
  mixing:
    kind: turbulence_model
    type: li_sawamoto
  bed:
    kind: stage
    type: granular_bed
    params: {d_small: 3.0e-3, d_large: 6.0e-3, n_small_layers: 0.0, n_large_layers: 4.0,
             domain_length_x: 0.036, domain_length_y: 0.036}
  forces:
    kind: stage
    type: fluid_forces
    params: {drag: drag}
  dem:
    kind: stage
    type: dem
    params: {contact_law: contacts, sample_interval: 0.01}
  fluid:
    kind: stage
    type: fluid_1d
    params:
      turbulence: mixing
      bottom: 0.0
      free_surface: 0.0687
      n_cells: 229
      fluid_time_step: 1.0e-5
      average_start: ${average_start}
  slices:
    kind: averager
    type: volume_slices
    params: {slice_thickness: 3.0e-4, z_bottom: 0.0, z_top: 0.0687, average_start: "${average_start}"}
  stress:
    kind: averager
    type: granular_stress
    params: {slice_thickness: 3.0e-4, z_bottom: 0.0, z_top: 0.0687, average_start: "${average_start}"}
  transport:
    kind: post_processor
    type: transport_rate
    params: {d_large: 6.0e-3, average_start: "${average_start}"}
  writer:
    kind: post_processor
    type: series_writer
    params: {group: /series/dem}
  transport_writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: bed.particles, to: dem.particles}
  - {from: bed.particles, to: forces.particles}
  - {from: fluid.fluid, to: forces.fluid, lag: 1}
  - {from: forces.exchange, to: fluid.exchange}
  - {from: dem.particles, to: slices.particles}
  - {from: dem.particles, to: stress.particles}
  - {from: dem.contacts, to: stress.contacts}
  - {from: dem.series, to: writer.series}
  - {from: slices.profiles, to: transport.profiles}
  - {from: transport.series, to: transport_writer.series}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [forces, dem]}
  - {every: 1.0e-2 s, run: [fluid]}
  - {every: 100, run: [slices, stress, transport]}
  - {every: 1000, run: [writer, transport_writer]}
run:
  time_step: 2.5e-5
  end_time: ${end_time}
  seed: ${seed}
