# YADE side of `tools/compare_yade`: the transport rate of our bedload scene,
# run by YADE from the same state for the same simulated time.
#
#   yade -n -j1 -x tools/yade/transport_scene.py MATCH.json
#
# MATCH.json (written by tools/compare_yade): checkpoint (a bedload checkpoint
# at the start of the flow), end_time (s, simulated time of the run from the
# checkpoint's state), average_start (s, measured the same way), bottom and
# free_surface (m, the fluid's domain), normal_stiffness (k_n of two large
# grains, N/m), own_time_step, d_large (m), out (result JSON), optionally phi_max
# and velocity_fluctuation (YADE's random walk of eddies on). yade_scene.py
# says what the YADE scene matches.
#
# Every sample_interval (0.1 s) of simulated time, the transport rate of the
# mobile spheres
#     Q_s = sum_i V_i v_x,i / (L_x L_y),   Q_s* = Q_s / sqrt((rho_p / rho_f - 1) g d_l^3)
# (the volume integral of phi <v_x>, as bedload's transport_rate), and from
# average_start on the engine's profiles (phiPart, vPart, vxFluid, the cell
# averages of the spheres and the fluid; <v_x> averaged in time with phi as
# weight, as bedload's), the engine's mixing length at the cell centres (from its
# eddy viscosity, l_m = sqrt(nu_t / |du/dz|) at the nodes) and the Shields number from the
# largest Reynolds stress, max_z R_xz / ((rho_p - rho_f) g cos(a) d_l), as
# bedload's theta_reynolds. Written: the Q_s* series, its mean over the
# average with the standard error of 1 s block means, the mean profiles on
# bedload's z (cell centres, z of the checkpoint's frame), wall time and dt.
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x sets __file__ to yade itself
import yade.config  # noqa: E402
from yade import O  # noqa: E402
from yade.wrapper import PyRunner  # noqa: E402
from yade_scene import Scene  # noqa: E402

SAMPLE_INTERVAL = 0.1
BLOCK_SECONDS = 1.0
SCENE, MATCH, RECORD = None, None, {"t": [], "qs_star": [], "phi": [], "phi_vx": [], "u_fluid": [], "mixing_length": [],
                                    "theta": []}


def solve_fluid():
    SCENE.solve_fluid()


def fluctuate():
    SCENE.fluctuate()


def transport_scale():
    fluid = SCENE.fluid
    return math.sqrt((SCENE.particle_density / fluid["fluid_density"] - 1.0) * fluid["gravity"] * MATCH["d_large"] ** 3)


def sample():
    """One row of the series; the profiles too once the average has started."""
    flux = 0.0
    for body_id in SCENE.mobile_ids:
        body = O.bodies[body_id]
        flux += 4.0 / 3.0 * math.pi * body.shape.radius ** 3 * body.state.vel[0]
    t = O.time - START_TIME
    RECORD["t"].append(t)
    RECORD["qs_star"].append(flux / SCENE.length ** 2 / transport_scale())
    if t < MATCH["average_start"] - 1e-9:
        return
    cells = SCENE.n_cells
    phi = list(SCENE.hydro.phiPart)[:cells]
    RECORD["phi"].append(phi)
    # phi <v_x>, so that the time average is phi-weighted as bedload's (vxPart is not filled in 2023.02a)
    RECORD["phi_vx"].append([f * velocity[0] for f, velocity in zip(phi, SCENE.hydro.vPart)])
    fluid_nodes = list(SCENE.hydro.vxFluid)  # 0 at the bottom, then the cells
    RECORD["u_fluid"].append(fluid_nodes[1:cells + 1])
    RECORD["mixing_length"].append(mixing_length_at_centres(fluid_nodes))
    fluid = SCENE.fluid
    weight = (SCENE.particle_density - fluid["fluid_density"]) * fluid["gravity"] * math.cos(SCENE.slope)
    RECORD["theta"].append(max(SCENE.hydro.ReynoldStresses) / (weight * MATCH["d_large"]))


def mixing_length_at_centres(fluid_nodes):
    """The engine's l_m at node j (the face under cell j), sqrt(nu_t / |du/dz|) with du/dz between the velocity
    nodes j and j + 1 (half a cell at the bottom), as its fluidResolution; 0 where du/dz = 0. Averaged to the cells'
    centres as bedload's profiles."""
    cells, dz = SCENE.n_cells, SCENE.dz
    viscosity = list(SCENE.hydro.turbulentViscosity)
    nodes = []
    for j in range(cells + 1):
        shear = (fluid_nodes[j + 1] - fluid_nodes[j]) / (0.5 * dz if j == 0 else dz)
        nodes.append(math.sqrt(viscosity[j] / abs(shear)) if shear != 0.0 else 0.0)
    return [0.5 * (nodes[k] + nodes[k + 1]) for k in range(cells)]


def block_error(t, values, start):
    """Standard error of the mean from 1 s block means over [start, end]."""
    chosen = [(ti, v) for ti, v in zip(t, values) if ti >= start - 1e-9]
    blocks = {}
    for ti, v in chosen:
        blocks.setdefault(int((ti - start + 1e-9) // BLOCK_SECONDS), []).append(v)
    means = [np.mean(b) for b in blocks.values()]
    return float(np.std(means, ddof=1) / math.sqrt(len(means))) if len(means) > 1 else float("nan")


def result(wall_seconds, steps):
    t, qs = RECORD["t"], RECORD["qs_star"]
    averaged = [v for ti, v in zip(t, qs) if ti >= MATCH["average_start"] - 1e-9]
    z = [SCENE.bottom + (k + 0.5) * SCENE.dz for k in range(SCENE.n_cells)]
    phi, phi_vx = np.mean(RECORD["phi"], axis=0), np.mean(RECORD["phi_vx"], axis=0)
    vx = np.divide(phi_vx, phi, out=np.zeros_like(phi), where=phi > 0)  # phi-weighted time average
    return {"qs_star": float(np.mean(averaged)), "qs_star_stderr_within": block_error(t, qs, MATCH["average_start"]),
            "theta_reynolds": float(np.mean(RECORD["theta"])),
            "series": {"t": t, "qs_star": qs},
            "profiles": {"z": z, "phi": phi.tolist(), "vx": vx.tolist(),
                         "u_fluid": np.mean(RECORD["u_fluid"], axis=0).tolist(),
                         "mixing_length": np.mean(RECORD["mixing_length"], axis=0).tolist()},
            "average_start": MATCH["average_start"], "end_time": MATCH["end_time"],
            "wall_seconds": wall_seconds, "steps": steps, "dt": (O.time - START_TIME) / max(steps, 1),
            "n_particles": len(SCENE.mobile_ids), **SCENE.stiffness_report(),
            "yade_version": str(yade.config.version)}


def main(match):
    global SCENE, MATCH, START_TIME
    MATCH = match
    SCENE = Scene(match, extra_engines=[PyRunner(command="sample()", virtPeriod=SAMPLE_INTERVAL, initRun=False)])
    start = time.perf_counter()
    START_TIME = O.time
    SCENE.match_stiffness()
    steps_before = O.iter
    reported = 0
    while O.time - START_TIME < match["end_time"] - 1e-12:
        O.run(1000, True)
        if not all(math.isfinite(q) for q in RECORD["qs_star"][-5:]):
            raise SystemExit(f"transport_scene: Q_s* not finite at t = {O.time - START_TIME:.4g} s")
        if int(O.time - START_TIME) > reported:  # progress, once per simulated second
            reported = int(O.time - START_TIME)
            print(f"transport_scene: t = {reported} s of {match['end_time']:.4g}, Q_s* {RECORD['qs_star'][-1]:.3f}, "
                  f"{time.perf_counter() - start:.0f} s wall", flush=True)
    with open(match["out"], "w") as stream:
        json.dump(result(time.perf_counter() - start, O.iter - steps_before), stream)


START_TIME = 0.0
with open(sys.argv[1]) as stream:
    main(json.load(stream))
sys.exit(0)
