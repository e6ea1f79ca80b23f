# what: a box mistyped 1000 times too long: the bed would not fit in memory (refused before anything is allocated)
# expect: 9:3: components.bed: the scene holds 1.51e+10 particles, about 3.01e+04 GB of memory; this machine has
format: bedload-workflow/1
name: bed_only
plugins: [contact_spring_dashpot, stage_bedload_bed]
physics: {slope: 0.1}
components:
  contacts: {kind: contact_law, type: linear_spring_dashpot}
  bed:
    kind: stage
    type: bedload_bed
    params:
      contact_law: contacts
      n_large_layers: 2.0
      theta: 0.45
      domain_length: 3.0e4
schedule:
  - {at: start, run: [bed]}
run: {time_step: 1.0e-3, end_time: 1.0e-3, seed: 0}
