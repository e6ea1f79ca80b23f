# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# Dry granular flow down a rough incline (GDR MiDi 2004): about 1,200 spheres of
# 3 mm, ten layers deep, in a 30 mm x 30 mm periodic box over a fixed rough
# bottom, on a 24 degree slope, without fluid. The grains are placed loose and
# rain onto the bottom, then flow. In the steady state the shear-to-normal
# stress ratio tau_p / P_p equals tan(24 deg) = 0.445 through the flowing
# depth, and the velocity profile is Bagnold's, v ~ H^(3/2) - (H - z)^(3/2).
# Profiles (phi, vx, pressure_p, tau_p and their kinetic/contact parts, mu_p)
# are averaged from `average_start` on and written to profiles.h5.
format: bedload-workflow/1
name: dry_incline
description: dry granular flow on a rough incline, tau/P = tan(angle) and a Bagnold profile
parameters:
  slope: {default: 0.4452, unit: "1", doc: tan of the incline angle (24 deg)}
  layers: {default: 10.0, unit: "1", doc: depth of the layer in grain layers}
  end_time: {default: 6.0, unit: s, doc: simulated time}
  average_start: {default: 3.0, unit: s, doc: start of the time average}
  seed: {default: 1, unit: "1", doc: random seed of the bed}
physics: {gravity: 9.81, slope: "${slope}", grain_density: 2500.0, fluid_density: 0.0}  # dry
plugins: [averager_slices, contact_spring_dashpot, stage_dem, stage_granular_bed]
components:
  contacts:
    kind: contact_law
    type: linear_spring_dashpot
    params: {restitution: 0.5, friction: 0.4, stiffness_rule: rigid_grain, stiffness_ratio: 1.0e4}
  bed:
    kind: stage
    type: granular_bed
    params:
      d_small: 3.0e-3
      d_large: 3.0e-3
      n_small_layers: ${layers}
      n_large_layers: 0.0
      domain_length_x: 0.03
      domain_length_y: 0.03
  dem:
    kind: stage
    type: dem
    params: {contact_law: contacts, sample_interval: 0.01}
  slices:
    kind: averager
    type: volume_slices
    params: {slice_thickness: 1.5e-3, z_bottom: 0.0, z_top: 0.12, average_start: "${average_start}"}
  stress:
    kind: averager
    type: granular_stress
    params: {slice_thickness: 1.5e-3, z_bottom: 0.0, z_top: 0.12, average_start: "${average_start}"}
  writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: bed.particles, to: dem.particles}
  - {from: dem.particles, to: slices.particles}
  - {from: dem.particles, to: stress.particles}
  - {from: dem.contacts, to: stress.contacts}
  - {from: dem.series, to: writer.series}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [dem]}
  - {every: 200, run: [slices, stress]}
  - {every: 1000, run: [writer]}
run:
  time_step: auto
  end_time: ${end_time}
  seed: ${seed}
