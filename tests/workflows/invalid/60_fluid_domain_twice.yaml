# what: a fluid given both a free surface and the scene of a bedload bed
# expect: 13:3: components.fluid: give the domain either by bottom/free_surface or by the scene input, not both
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
    params: {turbulence: mixing, bottom: -0.05, free_surface: 0.04}
graph:
  - {from: bed.scene, to: fluid.scene}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [fluid]}
run: {time_step: 1.0e-3, end_time: 1.0e-2, seed: 0}
