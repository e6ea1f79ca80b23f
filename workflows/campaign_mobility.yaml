# The paper's campaign (Chassagne et al. 2020, figs. 7-11): the bidisperse
# scene for theta from 0.1 to 1 and N_l in {0.5, 1, 2, 3, 4}, the monodisperse
# reference of each theta, and the size-ratio sweep r = d_l / d_s from 1.5 to
# 4 at theta = 0.45, N_l = 2 (d_l = 6 mm fixed). The grid runs in the paper's
# 30 d_s box (90 mm, 15 d_l); the sweep keeps that 90 mm box for every d_s
# (`box_length`), so that only the small grains change: in a 30 d_s box the
# r = 4 bed would be 7.5 d_l wide, finite-size effects where the paper's model fails.
# Each case is 4 replicas (seeds 1-4) of 20 s spin-up + 70 s of averages
# instead of the paper's one bed of 20 + 280 s: Q_s* is correlated over
# seconds and beds may keep an offset (docs/running.md, "Replicas"), so independent beds
# give an error that holds and halve any offset, for 20 % more simulated time.
# Days of computing; the campaign resumes where it stopped when run again.
#   bedload campaign workflows/campaign_mobility.yaml --threads 8
format: bedload-campaign/1
name: campaign_mobility
workflow: bidisperse_bedload.yaml
set: {average_time: 70.0}
replicas: 4
grid:
  theta: [0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 1.0]
  n_large_layers: [0.5, 1, 2, 3, 4]
size_ratio:
  theta: 0.45
  n_large_layers: 2
  d_small: [4.0e-3, 3.0e-3, 2.4e-3, 2.0e-3, 1.5e-3]
  box_length: 0.09
reference: {mixture: monodisperse}
threads_per_case: 2
regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
