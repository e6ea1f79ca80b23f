# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# The paper's first test of its model (Chassagne et al. 2020, sec. IV A), on
# two finished runs at the same theta: a bidisperse run and its monodisperse
# reference. Measures the additional transport Delta Q = Q_b - Q_m and the
# slip Delta v of the velocity profile above the interface, predicts
# Delta Q1 + Delta Q2 from the reference's profiles with that slip, and the
# predictive model's Delta Q; errors in percent of the bidisperse transport.
#   bedload run workflows/additional_transport.yaml \
#     --set mixture_run=runs/bidisperse_bedload --set reference_run=runs/monodisperse_reference
format: bedload-workflow/1
name: additional_transport
description: additional transport of a bidisperse run over its monodisperse reference, measured and predicted
parameters:
  mixture_run: {default: runs/bidisperse_bedload, doc: run folder of the bidisperse run}
  reference_run: {default: runs/monodisperse_reference, doc: run folder of the monodisperse reference}
plugins: [post_predictive_model]
components:
  compare:
    kind: post_processor
    type: additional_transport
    params: {mixture_run: "${mixture_run}", reference_run: "${reference_run}"}
schedule:
  - {at: start, run: [compare]}
run: {time_step: 1.0, end_time: 1.0, seed: 0}
