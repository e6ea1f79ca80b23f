# A tiny campaign of the quickstart scene in a 9 d_s box: two Shields numbers
# at N_l = 2, two size ratios (r = 1.5, 1.71) at theta = 0.45, and the
# monodisperse reference of each, 0.5 s of spin-up and 1 s of averaging:
# 265 s wall on one core, 151 s on two MPI ranks (mpirun -n 2), settling the
# beds included. The campaign test runs it shorter
# still (`--set spinup_time=0.05 --set average_time=0.1`).
#   bedload campaign workflows/campaign_quick.yaml --threads 2 && tools/plot_campaign runs/campaign_quick
format: bedload-campaign/1
name: campaign_quick
workflow: quickstart.yaml
set: {spinup_time: 0.5, average_time: 1.0, domain_length: 9.0, snapshot_interval: 10.0, sample_steps: 50}
grid:
  theta: [0.3, 0.45]
  n_large_layers: [2]
size_ratio:
  theta: 0.45
  n_large_layers: 2
  d_small: [4.0e-3, 3.5e-3]
reference: {mixture: monodisperse}
threads_per_case: 1
regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
