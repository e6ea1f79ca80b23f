# what: a Shields number so low that the water depth is below one grain above the bed
# expect: 11:44: components.bed.params.theta: the water depth this theta gives, h_w = 0.00452 m above the bed top, is less than one large diameter (0.006 m): the free surface would lie in the top layer of grains; raise theta
format: bedload-workflow/1
plugins: [contact_spring_dashpot, stage_bedload_bed, stage_fluid_1d, turbulence_mixing_length]
components:
  contacts: {kind: contact_law, type: linear_spring_dashpot}
  mixing: {kind: turbulence_model, type: li_sawamoto}
  bed:
    kind: stage
    type: bedload_bed
    params: {contact_law: contacts, theta: 0.05, domain_length: 10.0}
  fluid:
    kind: stage
    type: fluid_1d
    params: {turbulence: mixing}
graph:
  - {from: bed.scene, to: fluid.scene}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [fluid]}
run: {time_step: 1.0e-3, end_time: 1.0e-2, seed: 0}
