# what: a bed box shorter than four large diameters
# expect: 15:22: components.bed.params.domain_length: the box (domain_length d_small) must be longer than 4 d_large = 0.024 m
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
      n_large_layers: 2.0
      theta: 0.45
      domain_length: 6.0
schedule:
  - {at: start, run: [bed]}
run: {time_step: 1.0e-3, end_time: 1.0e-3, seed: 0}
