# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# The monodisperse reference with the modelling choices of YADE's
# HydroForceEngine scripts, the code of the paper's runs, where ours differ
# (docs/yade.md measures each): YADE's drag constant
# a = 0.44 (the paper's text says 0.4), the fluid velocity and solid fraction
# of the cell holding a grain's centre (ours: averaged over its volume), the
# solid fraction of its averageProfile (each sphere's slices mirrored about the
# centre of its cell; ours: exact), and the engine's default phi_max = 0.64 in
# the mixing length (the paper: 0.61).
# The mixing length starts at the top of the packing in both (the parent's
# mixing_origin). It steps at 0.15 t_c, the step of the comparisons that
# docs/yade.md reports (the parent now steps at 0.2 t_c; YADE's own step is
# about 0.19 t_c).
# tools/compare_yade runs it against YADE on the same beds:
#   tools/compare_yade --thetas 0.45
#   bedload run workflows/yade_equivalent.yaml --set theta=0.45
format: bedload-workflow/1
extends: monodisperse_reference.yaml
name: yade_equivalent
description: the monodisperse reference with YADE's drag constant, centre-cell sampling, mirrored sphere slices and phi_max 0.64
parameters:
  drag_constant: {default: 0.44, unit: "1", doc: "a of the drag closure (YADE's HydroForceEngine: 0.44)"}
  fluid_sampling: {default: centre_cell, doc: "fluid seen by a grain: the cell of its centre, as YADE"}
  sphere_slices: {default: mirrored_in_cell, doc: "a sphere's volume share in each cell: mirrored about its cell's centre, as YADE 2023.02a's averageProfile"}
  mixing_phi_max: {default: 0.64, unit: "1", doc: "phiMax of YADE's HydroForceEngine (its default)"}
  time_step_fraction: {default: 0.15, unit: "1", doc: "DEM step dt / t_c (that of docs/yade.md's comparisons)"}
