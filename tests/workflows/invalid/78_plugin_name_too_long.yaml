# what: a plugin name longer than a file name may be (the file system's limit must not escape as an exception)
# expect: 11:51: plugins[2]: plugin 'drag_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx' not found: no libbedload_drag_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.so in
# contains: (set BEDLOAD_PLUGIN_PATH or list the library's path)
format: bedload-workflow/1
name: settling_sphere
description: one sphere settling to its terminal velocity
parameters:
  diameter: {default: 3.0e-3, unit: m, doc: sphere diameter}
  end_time: {default: 0.5, unit: s, doc: simulated time}
  seed: {default: 0, unit: "1", doc: random seed (unused by this deterministic case)}
plugins: [drag_dallavalle, stage_settling_sphere, drag_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx]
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
      particle_density: 2500.0
      fluid_density: 1000.0
      kinematic_viscosity: 1.0e-6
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
