#!/usr/bin/python3
"""The monodisperse reference's time step is set by its 6 mm pairs at every
Shields number of the paper (0.1 to 1, the three bed heights of the H(theta)
rule): `bedload check` must report t_c of two mobile 6 mm grains,
    t_c = (w0 t_c)(zeta) / w0,  w0 = sqrt(k_n / m_eff),  k_n = R P_max d_l,  m_eff = m_l / 2,
    P_max = (rho_p - rho_f) phi_max g cos(a) H,   H = 8.5 / 10.5 / 16.5 d_l,
with zeta the damping ratio whose clipped collision restitutes e_n = 0.5
(Schwager & Poschel 2007). No class may exist for a rounding residue of
layers: an empty 3 mm class would halve t_c (and double the cost), which
this check fails by a factor 2 against its tolerance of 0.1 %.
usage: check_time_step.py BEDLOAD WORKFLOW"""
import math
import re
import subprocess
import sys

D_L, R, RHO_P, RHO_F, PHI_MAX, G, SLOPE, E_N = 6.0e-3, 1.0e4, 2500.0, 1000.0, 0.61, 9.81, 0.1, 0.5
THETAS = [0.1, 0.2, 0.3, 0.45, 0.5, 0.6, 0.7, 0.8, 1.0]


def clipped_collision(zeta):
    """(restitution, w0 t_c) of the clipped underdamped oscillator."""
    wd = math.sqrt(1.0 - zeta * zeta)
    duration = math.atan2(2.0 * zeta * wd, 2.0 * zeta * zeta - 1.0) / wd
    velocity = math.exp(-zeta * duration) * (math.cos(wd * duration) - zeta * math.sin(wd * duration) / wd)
    return -velocity, duration


def duration_times_w0(restitution):
    low, high = 0.0, 0.999
    for _ in range(200):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if clipped_collision(mid)[0] > restitution else (low, mid)
    return clipped_collision(0.5 * (low + high))[1]


def expected_contact_time(theta):
    height = (8.5 if theta <= 0.5 else 10.5 if theta <= 0.7 else 16.5) * D_L
    pressure = (RHO_P - RHO_F) * PHI_MAX * G * math.cos(math.atan(SLOPE)) * height
    mass = RHO_P * math.pi * D_L ** 3 / 6.0
    return duration_times_w0(E_N) / math.sqrt(R * pressure * D_L / (0.5 * mass))


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    failures = 0
    for theta in THETAS:
        out = subprocess.run([bedload, "check", workflow, "--set", f"theta={theta}"], capture_output=True, text=True,
                             check=True).stdout
        contact_time = float(re.search(r"smallest binary contact time t_c = ([0-9.eE+-]+) s", out).group(1))
        expected = expected_contact_time(theta)
        ok = abs(contact_time / expected - 1.0) < 1e-3
        failures += not ok
        print(f"theta {theta}: t_c = {contact_time:.4g} s, 6 mm pairs {expected:.4g} s {'ok' if ok else 'WRONG'}")
    sys.exit(1 if failures else 0)


main()
