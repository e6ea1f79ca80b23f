# what: a fluid with neither a free surface nor a scene
# expect: 7:3: components.fluid: no fluid domain: set bottom and free_surface, or connect the scene input
format: bedload-workflow/1
plugins: [stage_fluid_1d, turbulence_mixing_length]
components:
  mixing: {kind: turbulence_model, type: li_sawamoto}
  fluid:
    kind: stage
    type: fluid_1d
    params: {turbulence: mixing, n_cells: 50}
schedule:
  - {every: 1, run: [fluid]}
run: {time_step: 1.0e-3, end_time: 1.0e-2, seed: 0}
