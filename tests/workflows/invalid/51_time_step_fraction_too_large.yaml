# what: an auto step fraction beyond the stable 0.2 t_c
# expect: 47:71: components.dem.params.time_step_fraction: value 0.5 is out of range (0, 0.2]
# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# Two 3 mm glass-like spheres (2500 kg/m^3) colliding without gravity: the
# contact law of the paper checked against its closed forms. The spheres touch
# at t = 0, so the contact starts on a step. summary.json gets
# measured_restitution (equal to `restitution` with the clipping of the force
# taken into account), contact_duration, max_overlap and
# rebound_angular_velocity (from friction, for an oblique impact).
# Stiffness: the rigid-grain rule at the paper's pressure scale, P_max = 460 Pa
# ((rho_p - rho_f) phi_max g cos(a) H for the 8.5 d_l monodisperse bed).
# Try `--set pair.partner=fixed_sphere` or `--set pair.partner=wall`.
format: bedload-workflow/1
name: binary_collision
description: binary collision of two spheres, restitution and duration against closed forms
parameters:
  restitution: {default: 0.5, unit: "1", doc: normal restitution coefficient e_n}
  friction: {default: 0.4, unit: "1", doc: Coulomb friction coefficient mu_g}
  impact_velocity: {default: 0.5, unit: m/s, doc: relative speed at impact}
  impact_angle_deg: {default: 0.0, unit: deg, doc: angle between the velocity and the line of centres}
  diameter: {default: 3.0e-3, unit: m, doc: sphere diameter}
plugins: [contact_spring_dashpot, stage_binary_collision, stage_dem]
components:
  contacts:
    kind: contact_law
    type: linear_spring_dashpot
    params:
      restitution: ${restitution}
      friction: ${friction}
      stiffness_rule: rigid_grain
      stiffness_ratio: 1.0e4
      max_pressure: 460.0
      tangential_ratio: 0.5
  pair:
    kind: stage
    type: sphere_pair
    params:
      diameter: ${diameter}
      density: 2500.0
      partner: sphere
      impact_velocity: ${impact_velocity}
      impact_angle_deg: ${impact_angle_deg}
  dem:
    kind: stage
    type: dem
    params: {contact_law: contacts, gravity: 0.0, time_step_fraction: 0.5, sample_interval: 1.0e-5}
  probe:
    kind: post_processor
    type: collision_probe
  writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: pair.particles, to: dem.particles}
  - {from: dem.particles, to: probe.particles}
  - {from: dem.series, to: writer.series}
schedule:
  - {at: start, run: [pair]}
  - {every: 1, run: [dem, probe]}
  - {every: 100, run: [writer]}
run:
  time_step: auto
  end_time: 1.0e-3
  seed: 0
