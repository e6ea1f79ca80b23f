# what: arithmetic on a parameter that is not declared
# expect: 13:36: components.sphere.params.diameter: in ${diameter_mm / 1000}: unknown workflow parameter 'diameter_mm'
# contains: did you mean 'diameter_m'
format: bedload-workflow/1
parameters:
  diameter_m: {default: 3.0, unit: mm, doc: diameter}
plugins: [drag_dallavalle, stage_settling_sphere]
components:
  drag: {kind: drag_closure, type: dallavalle_richardson_zaki}
  sphere:
    kind: stage
    type: settling_sphere
    params: {drag: drag, diameter: "${diameter_mm / 1000}"}
schedule:
  - {every: 1, run: [sphere]}
run: {time_step: 1.0e-4, end_time: 1.0e-3, seed: 0}
