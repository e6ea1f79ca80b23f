# YADE side of `tools/bench`: our bedload scene, stepped by YADE for the same
# number of steps and timed the same way (the wall time of the stepping only).
#
#   yade -n -j1 -x tools/yade/bench_scene.py MATCH.json
#
# MATCH.json (written by tools/bench): checkpoint (a bedload checkpoint after
# the warm-up), steps, warmup_steps, bottom and free_surface (m, the fluid's
# domain), normal_stiffness (k_n of two large grains, N/m), own_time_step
# (true: YADE's own step), out (result JSON). yade_scene.py says what the
# YADE scene matches; the time stepper's cost is timed with the rest.
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x sets __file__ to yade itself
import yade.config  # noqa: E402
from yade import O  # noqa: E402
from yade_scene import Scene  # noqa: E402

SCENE = None


def solve_fluid():
    SCENE.solve_fluid()


def main(match):
    global SCENE
    SCENE = Scene(match)
    SCENE.match_stiffness()
    O.run(match["warmup_steps"], True)
    start, simulated_start = time.perf_counter(), O.time
    O.run(match["steps"], True)
    seconds, simulated = time.perf_counter() - start, O.time - simulated_start
    particles = len(SCENE.mobile_ids)  # mobile spheres, as bedload's n_particles counts them
    result = {"steps": match["steps"], "stepping_seconds": seconds, "n_particles": particles,
              "particle_steps_per_second": particles * match["steps"] / seconds,
              "steps_per_second": match["steps"] / seconds, "dt": simulated / match["steps"],
              "wall_seconds_per_simulated_second": seconds / simulated,
              "coupling_period": SCENE.coupling_period, "fluid_cells": SCENE.n_cells, **SCENE.stiffness_report(),
              "bodies": int(SCENE.checkpoint["radius"].size), "contacts": sum(1 for i in O.interactions if i.isReal),
              "yade_version": str(yade.config.version)}
    with open(match["out"], "w") as stream:
        json.dump(result, stream, indent=2)


with open(sys.argv[1]) as stream:
    main(json.load(stream))
sys.exit(0)
