# A tiny campaign of the quickstart scene (10 d_s box): two Shields numbers,
# two bed compositions, and the monodisperse reference of each theta; about
# 10 minutes on 2 cores. The table is runs/campaign_quick/campaign.csv.
#   bedload campaign workflows/campaign_quick.yaml --threads 2
format: bedload-campaign/1
name: campaign_quick
workflow: quickstart.yaml
set: {spinup_time: 1.0, average_time: 1.0}
grid:
  theta: [0.3, 0.45]
  n_large_layers: [1, 2]
reference: {mixture: monodisperse}
threads_per_case: 1
regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
