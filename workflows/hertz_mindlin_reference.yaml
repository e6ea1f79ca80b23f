# yaml-language-server: $schema=../schemas/workflow.schema.json
#
# The monodisperse reference with Hertz-Mindlin contacts in place of the
# paper's linear spring-dashpot: the same restitution (0.5, exact at every
# impact speed with Tsuji's damping) and friction (0.4), and a Young's modulus
# (1.26 GPa, nu = 0.3) that gives the linear law's overlap, 1e-4 d, under the
# bed's largest pressure. The contact time falls as v^-1/5, so the time step
# is sized at `impact_velocity` (1 m/s, above the grains' normal impacts in
# this flow). Only the contact law changes: docs/models.md, "Contact laws", compares Q_s*.
#   bedload run workflows/hertz_mindlin_reference.yaml --set theta=0.45
format: bedload-workflow/1
extends: monodisperse_reference.yaml
name: hertz_mindlin_reference
description: the monodisperse reference with Hertz-Mindlin contacts
parameters:
  contact_law: {default: hertz_contacts, doc: "Hertz-Mindlin contacts (the component hertz_contacts)"}
