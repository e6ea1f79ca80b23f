# what: a scene above the memory limit given with --max-memory
# expect: 10:3: components.bed: the scene holds 1.51e+04 particles, about 54 MB of memory; --max-memory allows 10 MB
# args: --max-memory 0.01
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
      domain_length: 30.0
schedule:
  - {at: start, run: [bed]}
run: {time_step: 1.0e-3, end_time: 1.0e-3, seed: 0}
