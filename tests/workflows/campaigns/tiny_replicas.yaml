# One mixture (theta 0.45, N_l = 2) and its reference, each as 2 replicas
# (seeds 1 and 2) in a 9 d_s box, 0.15 s a run: 4 runs, 2 ensembles, 1 row.
format: bedload-campaign/1
name: tiny_replicas
workflow: ../../../workflows/quickstart.yaml
set: {spinup_time: 0.05, average_time: 0.1, domain_length: 9.0, snapshot_interval: 10.0, sample_steps: 50}
grid:
  theta: [0.45]
  n_large_layers: [2]
reference: {mixture: monodisperse}
replicas: 2
