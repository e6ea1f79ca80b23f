# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# Clear water over a fixed rough bed, no mobile grains: the 1-D fluid model
# alone, with Prandtl's mixing length kappa (z + z_0) over a rough wall of
# Nikuradse roughness k_s = roughness_diameter (z_0 = k_s / 30). The flow starts
# from rest and reaches the steady state in which the bed shear stress equals
# the driving weight rho_f g h_w sin(a) and the velocity follows the log law
# u / u* = ln(z / z_0) / kappa near the bed. Writes u_fluid, nu_t and
# reynolds_stress under /profiles/ (averaged over the last 20 s).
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
