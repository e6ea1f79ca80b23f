# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# The paper's predictive model of the additional transport of a bidisperse bed
# (Chassagne et al. 2020, sec. IV): from the idealised bed (phi = phi_max
# below z = 0) and the mu(I) rheology, the creeping depth z_1, the velocity
# profile of the monodisperse bed, the slip Delta v of the large grains at the
# interface z_i = -N_l d_l and the additional transport Delta Q = Delta Q1 +
# Delta Q2. No DEM: it answers in milliseconds. Give theta_list and
# n_large_layers_list to tabulate a grid in the same call:
#   bedload run workflows/predictive_model.yaml --set theta=0.45 --set n_large_layers=2
#   bedload run workflows/predictive_model.yaml --set model.theta_list=[0.3,0.45,0.6] --set model.n_large_layers_list=[1,2,3]
format: bedload-workflow/1
name: predictive_model
description: the paper's predictive model of the additional mobility of a bidisperse bed
parameters:
  theta: {default: 0.45, unit: "1", doc: Shields number on d_large}
  n_large_layers: {default: 2.0, unit: "1", doc: layers of large grains over the small ones (N_l)}
  d_small: {default: 3.0e-3, unit: m, doc: small diameter}
  d_large: {default: 6.0e-3, unit: m, doc: large diameter}
  slope: {default: 0.1, unit: "1", doc: tan of the bed angle}
physics: {gravity: 9.81, slope: "${slope}", grain_density: 2500.0, fluid_density: 1000.0}
plugins: [post_predictive_model]
components:
  model:
    kind: post_processor
    type: predictive_mobility
    params:
      theta: ${theta}
      n_large_layers: ${n_large_layers}
      d_small: ${d_small}
      d_large: ${d_large}
schedule:
  - {at: start, run: [model]}
run: {time_step: 1.0, end_time: 1.0, seed: 0}
