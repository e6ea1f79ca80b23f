# The campaign test's sweep: the quickstart scene in a 9 d_s box for 0.15 s,
# two Shields numbers at N_l = 2 and their monodisperse references.
format: bedload-campaign/1
name: tiny
workflow: ../../../workflows/quickstart.yaml
set: {spinup_time: 0.05, average_time: 0.1, domain_length: 9.0, snapshot_interval: 10.0, sample_steps: 50}
grid:
  theta: [0.3, 0.45]
  n_large_layers: [2]
reference: {mixture: monodisperse}
