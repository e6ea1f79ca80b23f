# what: fluid cells (which are also the averaging slices) coarser than the small diameter
# expect: 13:3: components.fluid: n_cells: 20 cells over the bed and the flow (about 0.0917 m) are up to 0.00459 m high, coarser than the small diameter d_s = 0.003 m; the profiles would not resolve the grains: use n_cells >= 31
format: bedload-workflow/1
plugins: [contact_spring_dashpot, stage_bedload_bed, stage_fluid_1d, turbulence_mixing_length]
physics: {slope: 0.1}
components:
  contacts: {kind: contact_law, type: linear_spring_dashpot}
  mixing: {kind: turbulence_model, type: li_sawamoto}
  bed:
    kind: stage
    type: bedload_bed
    params: {contact_law: contacts, domain_length: 10.0}
  fluid:
    kind: stage
    type: fluid_1d
    params: {turbulence: mixing, n_cells: 20}
graph:
  - {from: bed.scene, to: fluid.scene}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [fluid]}
run: {time_step: 1.0e-3, end_time: 1.0e-2, seed: 0}
