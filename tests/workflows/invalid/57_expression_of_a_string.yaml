# what: arithmetic on a parameter that holds a string
# expect: 17:13: run.end_time: in ${2 * mode}: parameter 'mode' = 'fast' is not a number
format: bedload-workflow/1
parameters:
  mode: {default: fast, doc: a word}
plugins: [drag_dallavalle, stage_settling_sphere]
components:
  drag: {kind: drag_closure, type: dallavalle_richardson_zaki}
  sphere:
    kind: stage
    type: settling_sphere
    params: {drag: drag}
schedule:
  - {every: 1, run: [sphere]}
run:
  time_step: 1.0e-4
  end_time: "${2 * mode}"
