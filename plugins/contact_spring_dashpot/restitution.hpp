// Restitution of the clipped linear spring-dashpot (Schwager & Poschel 2007),
// in continuous time and at the DEM's discrete step.
//
// A binary collision with the normal force f = k delta + c d(delta)/dt,
// reduced mass m, is the damped oscillator
//     delta'' + 2 zeta w0 delta' + w0^2 delta = 0,  w0 = sqrt(k / m), zeta = c / (2 sqrt(k m)),
// from delta = 0, delta' = v0. A force that never pulls ends the contact when
// f = 0, before delta returns to 0. With w = w0 sqrt(1 - zeta^2), f = 0 at
//     w t_c = atan2(2 zeta sqrt(1 - zeta^2), 2 zeta^2 - 1)       (zeta < 1),
// and the restitution is e = -delta'(t_c) / v0. The naive e = exp(-pi zeta / sqrt(1 - zeta^2))
// (contact ending at delta = 0) over-damps: asking 0.5 of it gives a measured 0.55.
// The overdamped branch (zeta > 1) uses the hyperbolic forms; e -> 0 as zeta -> infinity.
//
// At a finite step dt the collision is that of the DEM engine's velocity
// Verlet (bedload/dem/engine.hpp), whose dashpot sees the predicted velocity
// v + dt a_old. A contact lasting a few steps then restitutes less than the
// continuous form, and by an amount that depends on where the first touching
// step falls: the impact phase, the first overlap delta_1 = phase v0 dt with
// phase uniform in [0, 1) over the collisions of a flow. At dt = 0.2 t_c and
// e = 0.5 the continuous zeta gives e from 0.39 to 0.52 over the phases, 0.450
// on average (0.487 at 0.1 t_c, 0.497 at 0.05 t_c). The discrete restitution
// depends only on zeta, w0 dt and the phase (the linear law has no velocity
// scale), so dampingRatioForRestitutionAtStep finds the zeta whose mean over
// the phases is e: the flow's collisions restitute e on average, at the spread
// the step leaves.
#pragma once

namespace bedload::plugins {

struct ClippedCollision {
  double restitution;         // e
  double duration_times_w0;   // w0 t_c
};

// e and w0 t_c for a damping ratio zeta >= 0.
ClippedCollision clippedCollision(double damping_ratio);
// The damping ratio whose clipped collision has restitution e in (0, 1].
double dampingRatioForRestitution(double restitution);

// Impact phases the mean over phases samples, at their midpoints.
inline constexpr int kImpactPhases = 64;
// e of the engine's discrete collision at the step w0 dt, first overlap phase v0 dt.
double discreteRestitution(double damping_ratio, double step_times_w0, double phase);
// e averaged over kImpactPhases phases spread evenly over [0, 1).
double meanDiscreteRestitution(double damping_ratio, double step_times_w0);
// The damping ratio whose discrete collisions at w0 dt restitute e in (0, 1) on
// average over the phases; dampingRatioForRestitution for w0 dt = 0 (continuous time).
double dampingRatioForRestitutionAtStep(double restitution, double step_times_w0);

}  // namespace bedload::plugins
