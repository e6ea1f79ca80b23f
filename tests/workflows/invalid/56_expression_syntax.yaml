# what: an arithmetic expression that does not parse
# expect: 15:36: run.end_time: in ${spinup + * 2}: unexpected '*' at character 10 of 'spinup + * 2'
format: bedload-workflow/1
parameters:
  spinup: {default: 1.0, unit: s, doc: spin-up}
plugins: [drag_dallavalle, stage_settling_sphere]
components:
  drag: {kind: drag_closure, type: dallavalle_richardson_zaki}
  sphere:
    kind: stage
    type: settling_sphere
    params: {drag: drag}
schedule:
  - {every: 1, run: [sphere]}
run: {time_step: 1.0e-4, end_time: "${spinup + * 2}", seed: 0}
