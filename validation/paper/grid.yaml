# The paper's grid, theta = 0.1 to 1 by N_l = 1, 2, 3, 4 with the
# monodisperse reference at each theta, in a 20 d_s box (60 mm, 10 d_l)
# instead of the paper's 30 d_s: 0.44 of the grains. The box's effect is
# measured on the theta = 0.45 row, which runs in both boxes (row.yaml holds
# the 30 d_s one). Protocol as row.yaml (docs/paper.md, "Protocol").
#   bedload campaign validation/paper/grid.yaml --out validation/paper/grid --threads 2
format: bedload-campaign/1
name: paper_grid
workflow: ../../workflows/bidisperse_bedload.yaml
set: {spinup_time: 20.0, average_time: 15.0, water_depth_from: nominal_top, bed.settle_damping: 0.2, snapshot_interval: 100.0,
      domain_length: 20.0, n_cells: 800}
grid:
  theta: [0.45, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0]
  n_large_layers: [1, 2, 3, 4]
reference: {mixture: monodisperse, time_step_fraction: 0.1}
threads_per_case: 1
checkpoint_every: 2.0
regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
