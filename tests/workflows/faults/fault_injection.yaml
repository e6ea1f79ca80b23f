# A small dry bed on an incline with the test plugin's fault injector, which
# breaks one particle at one step (fault: nan_velocity, escape, too_fast), or
# asks at that step for more memory than any machine has (out_of_memory).
# Used by check_failures.py: the run must stop at that step naming the particle.
format: bedload-workflow/1
name: fault_injection
parameters:
  fault: {default: nan_velocity, unit: "", doc: what the injector does}
  fault_step: {default: 400, unit: "1", doc: the step it does it at}
  fault_particle: {default: 123, unit: "1", doc: index of the particle}
physics: {slope: 0.4452, fluid_density: 0.0}  # dry
plugins: [contact_spring_dashpot, stage_dem, stage_granular_bed, averager_slices, test_nodes]
components:
  contacts:
    kind: contact_law
    type: linear_spring_dashpot
    params: {restitution: 0.5, friction: 0.4, stiffness_rule: rigid_grain, stiffness_ratio: 1.0e4}
  bed:
    kind: stage
    type: granular_bed
    params: {d_small: 3.0e-3, d_large: 3.0e-3, n_small_layers: 4.0, n_large_layers: 0.0, domain_length_x: 0.02,
             domain_length_y: 0.02}
  injector:
    kind: stage
    type: fault_injector
    params: {step: "${fault_step}", particle: "${fault_particle}", fault: "${fault}"}
  dem:
    kind: stage
    type: dem
    params: {contact_law: contacts, sample_interval: 1.0e-3}
  slices:
    kind: averager
    type: volume_slices
    params: {slice_thickness: 1.5e-3, z_bottom: 0.0, z_top: 0.03, average_start: 0.0}
  writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: bed.particles, to: injector.particles}
  - {from: bed.particles, to: dem.particles}
  - {from: dem.particles, to: slices.particles}
  - {from: dem.series, to: writer.series}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [injector, dem]}
  - {every: 100, run: [slices, writer]}
run:
  time_step: auto
  end_time: 0.05
  seed: 1
