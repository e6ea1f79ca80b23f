# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# README's main job: the paper's bidisperse scene (bidisperse_bedload.yaml:
# slope, materials, contact law and stiffness rule, fluid model, bed height
# rule) in a 10 d_s x 10 d_s box with a short spin-up and average, so that it
# finishes in minutes on 2 cores and still shows both classes moving. The
# first run settles the bed (cached in runs/bed_cache for later runs).
#   build/bin/bedload run workflows/quickstart.yaml --threads 2
#   /usr/bin/python3 tools/plot_profiles runs/quickstart
format: bedload-workflow/1
extends: bidisperse_bedload.yaml
name: quickstart
description: a small, short run of the paper's bidisperse bedload scene
parameters:
  theta: {default: 0.45, unit: "1", doc: Shields number on d_large (sets the water depth h_w)}
  n_large_layers: {default: 2.0, unit: "1", doc: layers of large grains over the small ones (N_l)}
  domain_length: {default: 10.0, unit: "1", doc: box length in x and y in units of d_small}
  spinup_time: {default: 1.5, unit: s, doc: simulated time before the averages start}
  average_time: {default: 3.5, unit: s, doc: simulated time of the averages}
  snapshot_interval: {default: 0.1, unit: s, doc: simulated time between particle snapshots}
  seed: {default: 1, unit: "1", doc: random seed of the bed}
