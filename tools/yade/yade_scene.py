# A bedload checkpoint rebuilt as a YADE scene: shared by bench_scene.py
# (speed) and transport_scene.py (transport rate). Imported by scripts that
# `yade -x` runs, so it takes YADE's names from the yade package.
#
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
#     100 steps;
#   - HydroForceEngine: Dallavalle drag (YADE's constant 0.44) with the
#     Richardson-Zaki exponent 3.1, applied to the mobile spheres (`ids`; the
#     fluid's drag term counts every sphere, the fixed ones too), Li &
#     Sawamoto mixing length (ilm 2: from the highest cell at phiMax) with the
#     engine's default phiMax 0.64 (ours: 0.61, the paper's), our number of
#     cells over our depth,
#     solved every coupling period with our fluid time step, starting from our
#     profile (workflows/yade_equivalent.yaml sets bedload's side to these);
#   - one thread (ompThreads = 1 and yade -j1).
# Not matched: YADE's sweep-and-prune collider against our cell list with a
# skin; YADE samples the fluid at the cell of a sphere's centre where the
# shipped workflows average over the sphere's volume (yade_equivalent.yaml
# samples as YADE).
import json
import math

import h5py
import numpy as np
from yade import O, Vector3
from yade.utils import sphere
from yade.wrapper import (Bo1_Sphere_Aabb, ForceResetter, GlobalStiffnessTimeStepper, HydroForceEngine,
                          Ig2_Sphere_Sphere_ScGeom, InsertionSortCollider, InteractionLoop,
                          Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic, NewtonIntegrator,
                          PyRunner, ViscElMat)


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


def coupling_period(workflow, type_name="fluid_1d"):
    """The simulated time between the calls of the component of `type_name`: its `every: T s` schedule entry."""
    names = {name for name, item in workflow["components"].items() if item["type"] == type_name}
    for entry in workflow["schedule"]:
        every = str(entry.get("every", ""))
        if names & set(entry["run"]) and every.endswith(" s"):
            return float(every[:-2])
    raise SystemExit(f"the schedule runs no {type_name} at a period in simulated time (`every: T s`)")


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


class Scene:
    """The checkpoint's scene in YADE's O, with the coupled fluid; `hydro` is its HydroForceEngine."""

    def __init__(self, match, extra_engines=()):
        """match: checkpoint, bottom and free_surface (m, the fluid's domain), normal_stiffness (k_n of two large
        grains, N/m), own_time_step, optionally phi_max (of the mixing length; the engine's default is 0.64) and
        velocity_fluctuation (true: the engine's random walk of eddies, off by default). extra_engines: engines run
        before the integrator (after the fluid solve)."""
        checkpoint = read_checkpoint(match["checkpoint"])
        workflow = checkpoint["workflow"]
        fluctuating = bool(match.get("velocity_fluctuation"))
        contacts, fluid, bed = (params_of(workflow, name) for name in ("linear_spring_dashpot", "fluid_1d",
                                                                        "bedload_bed"))
        self.checkpoint, self.fluid = checkpoint, fluid
        self.coupling_period, self.fluid_time_step = coupling_period(workflow), fluid["fluid_time_step"]
        self.slope = math.atan(fluid["slope"])
        gravity = Vector3(fluid["gravity"] * math.sin(self.slope), 0.0, -fluid["gravity"] * math.cos(self.slope))
        self.large_radius = float(checkpoint["radius"][checkpoint["fixed"] == 0].max())
        self.length = bed["domain_length"] * bed["d_small"]
        self.particle_density = bed["density"]
        self.bottom, top, self.n_cells = match["bottom"], match["free_surface"], int(fluid["n_cells"])
        self.dz = (top - self.bottom) / self.n_cells
        self.target_kn = match["normal_stiffness"]
        self.material = O.materials.append(
            ViscElMat(en=contacts["restitution"], et=0.0, young=self.target_kn / (2 * self.large_radius),
                      poisson=contacts["tangential_ratio"], density=bed["density"],
                      frictionAngle=math.atan(contacts["friction"])))
        O.periodic = True
        height = 4.0 * (top - self.bottom)
        self.shift = 0.25 * height - self.bottom
        O.cell.setBox(self.length, self.length, height)
        self.mobile_ids = add_spheres(checkpoint, self.material, self.shift)
        self.hydro = HydroForceEngine(
            densFluid=fluid["fluid_density"], viscoDyn=fluid["kinematic_viscosity"] * fluid["fluid_density"],
            zRef=self.bottom + self.shift, gravity=gravity, deltaZ=self.dz, expoRZ=3.1, lift=False, nCell=self.n_cells + 1,
            vCell=self.length * self.length * self.dz, radiusPart=self.large_radius, ids=self.mobile_ids,
            ompThreads=1)
        if "phi_max" in match:  # the mixing length's phi_max, instead of the engine's default
            self.hydro.phiMax = match["phi_max"]
        engines = [
            ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb()], allowBiggerThanPeriod=True),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                            [Law2_ScGeom_ViscElPhys_Basic()]),
            self.hydro,
            PyRunner(command="solve_fluid()", virtPeriod=self.coupling_period),
            *([PyRunner(command="fluctuate()", iterPeriod=1)] if fluctuating else []),
            *extra_engines,
            NewtonIntegrator(damping=0.0, gravity=gravity),
        ]
        O.dt = workflow["run"]["time_step"]
        if match.get("own_time_step"):
            engines.insert(-1, GlobalStiffnessTimeStepper(defaultDt=O.dt, viscEl=True, timeStepUpdateInterval=100,
                                                          timestepSafetyCoefficient=0.7))
        O.engines = engines
        self.hydro.initialization()  # sizes the engine's profiles from nCell
        profile = checkpoint["fluid_velocity"]
        self.hydro.vxFluid = [0.0, *profile, profile[-1]]
        self.hydro.ReynoldStresses = [0.0] * (self.n_cells + 1)
        self.hydro.turbulentFluctuation()
        if fluctuating:
            self.hydro.fluctTime = [0.0] * len(O.bodies)  # every grain draws an eddy at the first fluctuate()
            self.hydro.bedElevation = -self.bottom  # eddies above our z = 0, as bedload's yade_fluctuation
        self.hydro.averageProfile()
        self.measured_kn = None

    def solve_fluid(self):
        self.hydro.averageProfile()
        self.hydro.fluidResolution(self.coupling_period, self.fluid_time_step)

    def fluctuate(self):
        """The engine's random walk of eddies (turbulentFluctuationZDep), looked at every step as bedload's
        yade_random_walk: a grain whose eddy has lived its turnover time draws a new one, u' ~ u* N(0, 1) with
        u* = sqrt(R_xz / rho_f) of its cell."""
        self.hydro.dtFluct = O.dt
        self.hydro.turbulentFluctuationZDep()

    def match_stiffness(self):
        """One step, then k_n of a large pair read back and the Young modulus corrected to our k_n."""
        O.run(1, True)
        self.measured_kn = large_pair_stiffness(self.large_radius)
        if self.measured_kn and abs(self.measured_kn / self.target_kn - 1.0) > 1e-6:
            O.materials[self.material].young *= self.target_kn / self.measured_kn
            O.interactions.clear()
            O.run(1, True)
            self.measured_kn = large_pair_stiffness(self.large_radius)

    def stiffness_report(self):
        return {"large_pair_normal_stiffness": self.measured_kn, "target_normal_stiffness": self.target_kn,
                "largest_stiffness_mismatch": largest_stiffness_mismatch(self.target_kn, self.large_radius)}
