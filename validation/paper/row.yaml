# The paper's theta = 0.45 row and size-ratio sweep in the paper's box
# (30 d_s): N_l = 0.5, 1, 2, 3, 4 and the monodisperse reference, then
# r = d_l / d_s = 1.5, 2.5, 3, 4 at N_l = 2 (r = 2 is the row's N_l = 2 case).
# The protocol that fits a two-core machine (docs/paper.md, "Protocol"): one
# bed per case, the paper's 20 s spin-up, 15 s of averages, 800 fluid cells;
# the references at their mixtures' absolute step (0.1 of the 6 mm pair's
# t_c is 0.2 of the 3 mm pair's); the bed rained and the free surface placed
# as the authors' scripts do (numerical damping 0.2 while raining, the water
# depth above the nominal top), so that theta means what it means in the
# paper's figures.
#   bedload campaign validation/paper/row.yaml --out validation/paper/row --threads 2
format: bedload-campaign/1
name: paper_row
workflow: ../../workflows/bidisperse_bedload.yaml
set: {spinup_time: 20.0, average_time: 15.0, water_depth_from: nominal_top, bed.settle_damping: 0.2, snapshot_interval: 100.0,
      n_cells: 800}
grid:
  theta: [0.45]
  n_large_layers: [0.5, 1, 2, 3, 4]
size_ratio:
  theta: 0.45
  n_large_layers: 2
  d_small: [4.0e-3, 2.4e-3, 2.0e-3, 1.5e-3]
reference: {mixture: monodisperse, time_step_fraction: 0.1}
threads_per_case: 1
checkpoint_every: 2.0
regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
