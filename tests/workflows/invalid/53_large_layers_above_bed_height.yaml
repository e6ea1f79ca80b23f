# what: more large layers than the bed height holds (N_l d_l > H)
# expect: 13:23: components.bed.params.n_large_layers: N_l d_l exceeds the bed height H = 0.051 m
format: bedload-workflow/1
name: bed_only
plugins: [contact_spring_dashpot, stage_bedload_bed]
components:
  contacts: {kind: contact_law, type: linear_spring_dashpot}
  bed:
    kind: stage
    type: bedload_bed
    params:
      contact_law: contacts
      n_large_layers: 9.0
      theta: 0.45
      domain_length: 30.0
schedule:
  - {at: start, run: [bed]}
run: {time_step: 1.0e-3, end_time: 1.0e-3, seed: 0}
