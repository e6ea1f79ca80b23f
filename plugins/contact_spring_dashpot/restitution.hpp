// Restitution of the clipped linear spring-dashpot (Schwager & Poschel 2007).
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

}  // namespace bedload::plugins
