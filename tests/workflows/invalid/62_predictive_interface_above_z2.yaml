# what: the predictive model asked for an interface in the flowing layer (mu^p(z_i) >= mu_2)
# args: --set n_large_layers=0.5
# expect: 20:23: components.model.params.n_large_layers: the model does not apply: mu^p(z_i) = 1.692 >= mu_2 = 0.97
format: bedload-workflow/1
name: predictive_model
description: the paper's predictive model of the additional mobility of a bidisperse bed
parameters:
  theta: {default: 0.45, unit: "1", doc: Shields number on d_large}
  n_large_layers: {default: 2.0, unit: "1", doc: layers of large grains over the small ones (N_l)}
  d_small: {default: 3.0e-3, unit: m, doc: small diameter}
  d_large: {default: 6.0e-3, unit: m, doc: large diameter}
  slope: {default: 0.1, unit: "1", doc: tan of the bed angle}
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
      slope: ${slope}
schedule:
  - {at: start, run: [model]}
run: {time_step: 1.0, end_time: 1.0, seed: 0}
