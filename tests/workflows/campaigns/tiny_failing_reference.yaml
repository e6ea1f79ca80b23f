# A campaign_quick-like sweep whose references stop at once (an overlap limit below the
# settled bed's): their mixtures are recorded as failed, with the message.
format: bedload-campaign/1
name: tiny_failing_reference
workflow: ../../../workflows/quickstart.yaml
set: {spinup_time: 0.05, average_time: 0.1, domain_length: 9.0, snapshot_interval: 10.0, sample_steps: 50}
grid:
  theta: [0.3, 0.45]
  n_large_layers: [2]
reference: {mixture: monodisperse, dem.max_overlap_ratio: 1.0e-5}
