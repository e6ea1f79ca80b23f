# what: the fluid's coupling period set as a parameter, where it is now the schedule's
# expect: 28:7: components.fluid.params.coupling_period: 'coupling_period' is no longer a parameter of stage type 'fluid_1d': the coupling period is a schedule entry now
format: bedload-workflow/1
name: clear_water
description: turbulent clear-water flow over a rough fixed bed, 1-D mixing-length model
parameters:
  water_depth: {default: 0.0407, unit: m, doc: flow depth h_w (theta = 0.45 on 6 mm grains)}
  slope: {default: 0.1, unit: "1", doc: tan of the bed slope}
  roughness_diameter: {default: 6.0e-3, unit: m, doc: Nikuradse roughness k_s of the bed}
  n_cells: {default: 200, unit: "1", doc: fluid cells}
physics: {gravity: 9.81, slope: "${slope}", fluid_density: 1000.0, fluid_viscosity: 1.0e-6}
plugins: [stage_fluid_1d, turbulence_mixing_length]
components:
  mixing:
    kind: turbulence_model
    type: prandtl
    params: {kappa: 0.41, roughness_diameter: "${roughness_diameter}"}
  fluid:
    kind: stage
    type: fluid_1d
    params:
      turbulence: mixing
      bottom: 0.0
      free_surface: ${water_depth}
      n_cells: ${n_cells}
      stretching: 20.0
      fluid_time_step: 1.0e-3
      coupling_period: 1.0e-2
      average_start: 40.0
  writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: fluid.series, to: writer.series}
schedule:
  - {every: 1.0e-2 s, run: [fluid]}
  - {every: 100, run: [writer]}
run:
  time_step: auto
  end_time: 60.0
  seed: 0
