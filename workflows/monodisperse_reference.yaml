# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# The paper's monodisperse reference: bidisperse_bedload.yaml with every mobile
# grain large (d_l = 6 mm) and the same bed height H(theta), over a rough
# bottom of fixed 6 mm spheres (the grains' own size: on 3 mm spheres this bed
# orders into layers and slides after ~10 s, see docs/scene.md, "The rough bottom").
# The additional transport of a mixture is measured against this run at the
# same theta. It steps at the parent's 0.2 t_c: on three beds its Q_s* is
# within -0.1 +- 0.7 % of 0.05 t_c's and a resting bed of 6 mm grains does not
# creep below 0.22 t_c (docs/performance.md, "Speed against error"). The
# campaigns' references run bidisperse_bedload.yaml with `mixture:
# monodisperse`, the same scene with the same numerics.
#   bedload run workflows/monodisperse_reference.yaml --set theta=0.45
format: bedload-workflow/1
extends: bidisperse_bedload.yaml
name: monodisperse_reference
description: the paper's monodisperse reference scene, all grains large
parameters:
  mixture: {default: monodisperse, doc: "all mobile grains large, with the bed height of the bidisperse runs"}
