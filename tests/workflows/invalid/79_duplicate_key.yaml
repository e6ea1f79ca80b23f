# what: a key given twice in one mapping (yaml-cpp keeps both and a lookup takes the first, silently)
# expect: 23:7: components.sphere.params.diameter: the key is given twice (first at line 22): a later value would be ignored; keep one
format: bedload-workflow/1
name: settling_sphere
description: one sphere settling to its terminal velocity
parameters:
  diameter: {default: 3.0e-3, unit: m, doc: sphere diameter}
  end_time: {default: 0.5, unit: s, doc: simulated time}
  seed: {default: 0, unit: "1", doc: random seed (unused by this deterministic case)}
physics: {gravity: 9.81, grain_density: 2500.0, fluid_density: 1000.0, fluid_viscosity: 1.0e-6}
plugins: [drag_dallavalle, drag_stokes, stage_settling_sphere]
components:
  drag:
    kind: drag_closure
    type: dallavalle_richardson_zaki
    params: {a: 0.4, b: 24.4, hindrance_exponent: 3.1}
  sphere:
    kind: stage
    type: settling_sphere
    params:
      drag: drag
      diameter: ${diameter}
      diameter: 4.0e-3
      sample_interval: 1.0e-3
  writer:
    kind: post_processor
    type: series_writer
graph:
  - {from: sphere.series, to: writer.series}
schedule:
  - {every: 1, run: [sphere]}
  - {every: 50, run: [writer]}
run:
  time_step: auto
  end_time: ${end_time}
  seed: ${seed}
