# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# The paper's bidisperse bedload scene (Chassagne et al. 2020): N_l layers of
# large grains (d_l = 6 mm) over small ones (d_s = 3 mm) on a rough fixed
# bottom, bed height H = 8.5 / 10.5 / 16.5 d_l by theta, in a periodic box of
# domain_length x domain_length d_s on a 10 % slope, under a turbulent flow
# whose depth above the bed top sets the Shields number theta on d_l.
# Physics: spring-dashpot contacts (e = 0.5 with the clipping, mu_g = 0.4,
# k_n = 1e4 P_max d), Dallavalle drag with Richardson-Zaki hindrance,
# buoyancy normal to the bed, Li & Sawamoto mixing length from the top of
# the packing (as the paper's code, YADE's HydroForceEngine); the fluid is
# solved every 1e-2 s in steps of 1e-5 s on the slices' grid (each grain
# sampling it every 3e-4 s, dragged at every step), so every
# profile in profiles.h5 shares /profiles/z (z = 0 at the bed top at rest).
# Protocol: spin-up, then time averages over average_time (the paper: 20 s
# then 280 s). Settled beds are cached in ../bed_cache and reused by any run
# with the same bed (a sweep over theta settles each bed height once).
#   bedload run workflows/bidisperse_bedload.yaml --set theta=0.45 --set n_large_layers=2
format: bedload-workflow/1
name: bidisperse_bedload
description: the paper's bidisperse bedload scene, large grains over small under a turbulent flow
parameters:
  theta: {default: 0.45, unit: "1", doc: Shields number on d_large (sets the water depth h_w)}
  water_depth_from: {default: measured_top, doc: "where h_w is measured from: measured_top (the settled bed's top, z = 0) or nominal_top (the top the layer rule promises, as the authors' YADE scripts; docs/scene.md, \"The water depth\")"}
  n_large_layers: {default: 2.0, unit: "1", doc: layers of large grains over the small ones (N_l)}
  mixture: {default: bidisperse, doc: "bidisperse, or monodisperse: the reference, all large with the same H"}
  d_small: {default: 3.0e-3, unit: m, doc: small diameter}
  d_large: {default: 6.0e-3, unit: m, doc: large diameter}
  slope: {default: 0.1, unit: "1", doc: "bed slope tan(a) (the paper: 0.1)"}
  grain_density: {default: 2500.0, unit: kg/m^3, doc: grain density rho_p}
  fluid_density: {default: 1000.0, unit: kg/m^3, doc: fluid density rho_f}
  domain_length: {default: 30.0, unit: "1", doc: box length in x and y in units of d_small}
  spinup_time: {default: 20.0, unit: s, doc: "simulated time before the averages start (with start_after_transient: the longest spin-up)"}
  average_time: {default: 280.0, unit: s, doc: "simulated time of the averages (with target_error: the longest)"}
  start_after_transient: {default: false, doc: "start the averages when Q_s*'s transient has ended, detected as the run goes (MSER), between spinup_floor and spinup_time (docs/averaging.md)"}
  spinup_floor: {default: 5.0, unit: s, doc: earliest start of the averages with start_after_transient}
  target_error: {default: 0.0, unit: "1", doc: "relative standard error of the mean Q_s* at which the run ends (0: average for average_time; docs/averaging.md)"}
  n_cells: {default: 300, unit: "1", doc: cells of the fluid grid and slices of the profiles}
  sample_steps: {default: 1000, unit: "1", doc: "DEM steps between profile samples (every 5th of the samples at 200 steps moves Q_s* by under 1e-4, a thirtieth of its error over 140 s; docs/performance.md, \"Profile sampling\")"}
  snapshot_interval: {default: 1.0, unit: s, doc: simulated time between particle snapshots}
  seed: {default: 1, unit: "1", doc: random seed of the bed}
  drag_constant: {default: 0.4, unit: "1", doc: "a of the drag closure, C_D = (a + b / Re_p) (1 - phi)^-3.1 (the paper's 0.4; YADE's code has 0.44)"}
  fluid_sampling: {default: sphere_average, doc: "fluid seen by a grain: sphere_average (over its volume) or centre_cell (YADE's)"}
  sphere_slices: {default: exact, doc: "a sphere's volume share in each fluid cell: exact, or mirrored_in_cell (mirrored about its cell's centre, as YADE 2023.02a)"}
  mixing_phi_max: {default: 0.61, unit: "1", doc: "phi_max of the Li & Sawamoto mixing length (the paper's 0.61; YADE's HydroForceEngine default 0.64)"}
  mixing_origin: {default: top_of_packing, doc: "start of the mixing-length integral: top_of_packing (the top of the highest cell where phi reaches phi_max, as YADE's HydroForceEngine, the paper's code), or fluid_bottom"}
  contact_law: {default: contacts, doc: "the grains' contact law, a component: contacts (the paper's linear spring-dashpot) or hertz_contacts (Hertz-Mindlin)"}
  time_step_fraction: {default: 0.2, unit: "1", doc: "DEM step dt / t_c, t_c the smallest binary contact time (the largest within 2 % of 0.05 t_c on the monodisperse and N_l = 2 beds, and the stable limit; docs/performance.md, \"Speed against error\")"}
  impact_velocity: {default: 1.0, unit: m/s, doc: "fastest normal impact the time step is sized for (Hertz-Mindlin's contact time falls as v^-1/5; the linear law ignores it)"}
  coupling_period: {default: 1.0e-2, unit: s, doc: "simulated time between fluid solves (the paper's 1e-2 s)"}
  resample_period: {default: 3.0e-4, unit: s, doc: "simulated time between fresh samples of the fluid each grain sees (its place on the grid, u_p, phi_p, beta_p); the steps in between drag it with their own grain velocity (0: every step)"}
  velocity_fluctuation: {default: no_fluctuation, doc: "turbulent velocity fluctuation the grains see, a component: no_fluctuation (the paper's text names none) or yade_fluctuation (the random walk of eddies of YADE's HydroForceEngine)"}
  fluid_spinup: {default: 0.0, unit: s, doc: "fluid time solved alone over the held bed at the start of the flow, before the grains feel it (YADE's scripts: 1 s; 0: none)"}
physics:  # the scene's constants, read by every stage that needs them
  gravity: 9.81
  slope: ${slope}
  grain_density: ${grain_density}
  fluid_density: ${fluid_density}
  fluid_viscosity: 1.0e-6
plugins: [averager_slices, contact_hertz_mindlin, contact_spring_dashpot, drag_dallavalle, fluctuation_random_walk, post_bed_structure, post_particle_snapshots, post_surface_diameter,
          post_transport_rate, stage_bedload_bed, stage_dem, stage_fluid_1d, stage_fluid_forces, turbulence_mixing_length]
components:
  contacts:
    kind: contact_law
    type: linear_spring_dashpot
    params: {restitution: 0.5, friction: 0.4, stiffness_rule: rigid_grain, stiffness_ratio: 1.0e4}
  hertz_contacts:  # the same e_n and mu_g; E gives the linear law's overlap, 1e-4 d, under P_max = 460 Pa
    kind: contact_law
    type: hertz_mindlin
    params: {young_modulus: 1.26e9, poisson_ratio: 0.3, restitution: 0.5, friction: 0.4}
  drag:
    kind: drag_closure
    type: dallavalle_richardson_zaki
    params: {a: "${drag_constant}"}
  no_fluctuation: {kind: velocity_fluctuation, type: none}
  yade_fluctuation:  # eddies above z = 0, the bed top at rest
    kind: velocity_fluctuation
    type: yade_random_walk
    params: {bed_elevation: 0.0}
  mixing:
    kind: turbulence_model
    type: li_sawamoto
    params: {phi_max: "${mixing_phi_max}", origin: "${mixing_origin}"}
  bed:
    kind: stage
    type: bedload_bed
    params:
      contact_law: "${contact_law}"
      mixture: ${mixture}
      theta: ${theta}
      water_depth_from: ${water_depth_from}
      n_large_layers: ${n_large_layers}
      d_small: ${d_small}
      d_large: ${d_large}
      domain_length: ${domain_length}
  forces:
    kind: stage
    type: fluid_forces
    params: {drag: drag, sampling: "${fluid_sampling}", sphere_slices: "${sphere_slices}",
             fluctuation: "${velocity_fluctuation}", resample_period: "${resample_period}"}
  dem:
    kind: stage
    type: dem
    params: {contact_law: "${contact_law}", sample_interval: 0.01, impact_velocity: "${impact_velocity}",
             time_step_fraction: "${time_step_fraction}"}
  fluid:
    kind: stage
    type: fluid_1d
    params: {turbulence: mixing, n_cells: "${n_cells}", average_start: "${spinup_time}",
             held_bed_spinup: "${fluid_spinup}"}
  slices:
    kind: averager
    type: volume_slices
    params: {average_start: "${spinup_time}"}
  stress:  # contacts spread by volume shares: P^p and tau^p then balance the volume-weighted loads
    kind: averager
    type: granular_stress
    params: {average_start: "${spinup_time}", contact_spreading: volume}
  transport:
    kind: post_processor
    type: transport_rate
    params: {d_large: "${d_large}", average_start: "${spinup_time}", start_after_transient: "${start_after_transient}",
             transient_floor: "${spinup_floor}", average_time: "${average_time}", target_error: "${target_error}"}
  surface:
    kind: post_processor
    type: surface_diameter
    params: {d_small: "${d_small}", d_large: "${d_large}", average_start: "${spinup_time}"}
  structure:  # layering of the deep bed and slip of its lowest layer: warns when the bed orders or slides
    kind: post_processor
    type: bed_structure
    params: {average_start: "${spinup_time}"}
  structure_writer:
    kind: post_processor
    type: series_writer
    params: {group: /bed_structure}
  snapshots:
    kind: post_processor
    type: vtk_snapshots
    params: {interval: "${snapshot_interval}"}
  series_writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: bed.particles, to: dem.particles}
  - {from: bed.particles, to: forces.particles}
  - {from: bed.scene, to: fluid.scene}
  - {from: fluid.fluid, to: forces.fluid, lag: 1}
  - {from: forces.exchange, to: fluid.exchange}
  - {from: dem.particles, to: slices.particles}
  - {from: fluid.fluid, to: slices.fluid}
  - {from: dem.particles, to: stress.particles}
  - {from: dem.contacts, to: stress.contacts}
  - {from: fluid.fluid, to: stress.fluid}
  - {from: slices.profiles, to: transport.profiles}
  - {from: dem.series, to: transport.dem_series}
  - {from: slices.profiles, to: surface.profiles}
  - {from: dem.particles, to: structure.particles}
  - {from: bed.scene, to: structure.scene}
  - {from: structure.series, to: structure_writer.series}
  - {from: dem.particles, to: snapshots.particles}
  - {from: transport.series, to: series_writer.series}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [forces, dem]}
  - {every: "${coupling_period} s", run: [fluid]}
  - {every: "${sample_steps}", run: [slices, stress, transport, surface, structure]}
  - {every: 100, run: [snapshots]}
  - {every: 5000, run: [series_writer, structure_writer]}
run:
  time_step: auto
  end_time: "${spinup_time + average_time}"
  seed: ${seed}
