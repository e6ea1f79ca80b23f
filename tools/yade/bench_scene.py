# YADE side of `tools/bench`: our bedload scene, stepped by YADE for the same
# number of steps and timed the same way (the wall time of the stepping only).
#
#   yade -n -j1 -x tools/yade/bench_scene.py MATCH.json
#
# MATCH.json (written by tools/bench): checkpoint (a bedload checkpoint after
# the warm-up), steps, warmup_steps, bottom and free_surface (m, the fluid's
# domain), normal_stiffness (k_n of two large grains, N/m), own_time_step
# (true: YADE's own step, below), out (result JSON).
# From the checkpoint: every sphere's position, radius, velocity and fixed
# flag, the fluid velocity profile, and the resolved workflow (contact law,
# time step, coupling period, fluid grid, slope, densities). Matched, as far
# as YADE expresses them:
#   - the same spheres in the same state, periodic in x and y, the same box;
#   - linear spring-dashpot contacts (ViscElMat, Law2_ScGeom_ViscElPhys_Basic):
#     k_n of a live large-large contact equal to ours (read back and corrected
#     once, since YADE combines the materials' Young moduli its own way), and
#     the largest mismatch of k_n over all live contacts (other sizes, fixed
#     spheres) reported against our rule k_n = R P_max 2 d_i d_j / (d_i + d_j),
#     k_s / k_n = our tangential ratio, our e_n (YADE's dashpot comes from e_n
#     without our correction for the clipped force), our Coulomb friction;
#   - our fixed time step, or with own_time_step YADE's default step as its
#     HydroForceEngine example scripts set it: GlobalStiffnessTimeStepper
#     (viscEl, timestepSafetyCoefficient 0.7) in the engine list, every
#     100 steps (its cost is timed with the rest);
#   - HydroForceEngine: Dallavalle drag with the Richardson-Zaki exponent 3.1,
#     mixing-length turbulence, our number of cells over our depth, solved every
#     coupling period with our fluid time step, starting from our profile;
#   - one thread (ompThreads = 1 and yade -j1).
# Not matched: YADE's sweep-and-prune collider against our cell list with a skin.
import json
import math
import sys
import time

import h5py
import numpy as np


def read_checkpoint(file):
    with h5py.File(file, "r") as h5:
        particles = h5["nodes/bed/ports/particles"]
        scene = {name: np.array(particles[name]) for name in ("position", "velocity", "radius", "fixed")}
        scene["fluid_velocity"] = np.array(h5["nodes/fluid/ports/fluid/velocity"])
        scene["workflow"] = json.loads(bytes(h5["checkpoint/workflow"][:]).decode())
    return scene


def params_of(workflow, type_name):
    for item in workflow["components"].values():
        if item["type"] == type_name:
            return item["params"]
    raise SystemExit(f"the workflow has no component of type {type_name}")


def add_spheres(scene, material, shift):
    """The checkpoint's spheres, lifted by `shift` into the periodic cell; the ids of the mobile ones."""
    mobile_ids = []
    for i, radius in enumerate(scene["radius"]):
        fixed = bool(scene["fixed"][i])
        x, y, z = scene["position"][i]
        body_id = O.bodies.append(sphere((x, y, z + shift), radius, fixed=fixed, material=material))
        if not fixed:
            O.bodies[body_id].state.vel = Vector3(*scene["velocity"][i])
            mobile_ids.append(body_id)
    return mobile_ids


def large_pair_stiffness(large_radius):
    """k_n of a live contact between two mobile spheres of the large size (None before any)."""
    for interaction in O.interactions:
        if not interaction.isReal:
            continue
        a, b = O.bodies[interaction.id1], O.bodies[interaction.id2]
        if a.dynamic and b.dynamic and min(a.shape.radius, b.shape.radius) > 0.999 * large_radius:
            return interaction.phys.kn
    return None


def largest_stiffness_mismatch(target_kn, large_radius):
    """max |k_n(YADE) / k_n(bedload) - 1| over the live contacts; ours is k_n = R P_max 2 d_i d_j / (d_i + d_j),
    i.e. the large-large target times 2 r_i r_j / ((r_i + r_j) r_large)."""
    worst = 0.0
    for interaction in O.interactions:
        if not interaction.isReal:
            continue
        r1, r2 = O.bodies[interaction.id1].shape.radius, O.bodies[interaction.id2].shape.radius
        ours = target_kn * 2.0 * r1 * r2 / ((r1 + r2) * large_radius)
        worst = max(worst, abs(interaction.phys.kn / ours - 1.0))
    return worst


def solve_fluid():
    hydro.averageProfile()
    hydro.fluidResolution(COUPLING["period"], COUPLING["fluid_time_step"])


COUPLING = {}


def main(match):
    scene = read_checkpoint(match["checkpoint"])
    workflow = scene["workflow"]
    contacts, fluid, bed = (params_of(workflow, name) for name in ("linear_spring_dashpot", "fluid_1d", "bedload_bed"))
    COUPLING.update(period=fluid["coupling_period"], fluid_time_step=fluid["fluid_time_step"])
    slope = math.atan(fluid["slope"])
    gravity = Vector3(fluid["gravity"] * math.sin(slope), 0.0, -fluid["gravity"] * math.cos(slope))
    large_radius = float(scene["radius"][scene["fixed"] == 0].max())
    length = bed["domain_length"] * bed["d_small"]
    bottom, top, n_cells = match["bottom"], match["free_surface"], int(fluid["n_cells"])
    dz = (top - bottom) / n_cells
    target_kn = match["normal_stiffness"]
    material = O.materials.append(ViscElMat(en=contacts["restitution"], et=0.0, young=target_kn / (2 * large_radius),
                                            poisson=contacts["tangential_ratio"], density=bed["density"],
                                            frictionAngle=math.atan(contacts["friction"])))
    O.periodic = True
    height = 4.0 * (top - bottom)
    shift = 0.25 * height - bottom
    O.cell.setBox(length, length, height)
    mobile_ids = add_spheres(scene, material, shift)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()], allowBiggerThanPeriod=True),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                        [Law2_ScGeom_ViscElPhys_Basic()]),
        HydroForceEngine(densFluid=fluid["fluid_density"], viscoDyn=fluid["kinematic_viscosity"] * fluid["fluid_density"],
                         zRef=bottom + shift, gravity=gravity, deltaZ=dz, expoRZ=3.1, lift=False, nCell=n_cells + 1,
                         vCell=length * length * dz, radiusPart=large_radius, ids=mobile_ids, ompThreads=1,
                         label="hydro"),
        PyRunner(command="solve_fluid()", virtPeriod=COUPLING["period"]),
        NewtonIntegrator(damping=0.0, gravity=gravity),
    ]
    O.dt = workflow["run"]["time_step"]
    if match.get("own_time_step"):
        O.engines = O.engines[:-1] + [GlobalStiffnessTimeStepper(defaultDt=O.dt, viscEl=True, timeStepUpdateInterval=100,
                                                                 timestepSafetyCoefficient=0.7), O.engines[-1]]
    hydro.initialization()  # sizes the engine's profiles from nCell
    profile = scene["fluid_velocity"]
    hydro.vxFluid = [0.0, *profile, profile[-1]]
    hydro.ReynoldStresses = [0.0] * (n_cells + 1)
    hydro.turbulentFluctuation()
    hydro.averageProfile()

    O.run(1, True)
    measured_kn = large_pair_stiffness(large_radius)
    if measured_kn and abs(measured_kn / target_kn - 1.0) > 1e-6:
        O.materials[material].young *= target_kn / measured_kn
        O.interactions.clear()
        O.run(1, True)
        measured_kn = large_pair_stiffness(large_radius)
    O.run(match["warmup_steps"], True)
    start, simulated_start = time.perf_counter(), O.time
    O.run(match["steps"], True)
    seconds, simulated = time.perf_counter() - start, O.time - simulated_start
    particles = len(mobile_ids)  # mobile spheres, as bedload's n_particles counts them
    result = {"steps": match["steps"], "stepping_seconds": seconds, "n_particles": particles,
              "particle_steps_per_second": particles * match["steps"] / seconds,
              "steps_per_second": match["steps"] / seconds, "dt": simulated / match["steps"],
              "wall_seconds_per_simulated_second": seconds / simulated,
              "coupling_period": COUPLING["period"], "fluid_cells": n_cells,
              "large_pair_normal_stiffness": measured_kn, "target_normal_stiffness": target_kn,
              "largest_stiffness_mismatch": largest_stiffness_mismatch(target_kn, large_radius),
              "bodies": int(scene["radius"].size), "contacts": sum(1 for i in O.interactions if i.isReal),
              "yade_version": str(yade.config.version)}
    with open(match["out"], "w") as stream:
        json.dump(result, stream, indent=2)


with open(sys.argv[1]) as stream:
    main(json.load(stream))
sys.exit(0)
