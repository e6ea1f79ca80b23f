// Restitution of a Hertz contact with Tsuji's damping (Tsuji, Tanaka & Ishida 1992).
//
// A binary collision with the normal force f = k delta^(3/2) + alpha sqrt(m k) delta^(1/4) d(delta)/dt
// (reduced mass m, impact speed v0) becomes, in the units delta* = (m v0^2 / k)^(2/5)
// and tau = delta* / v0,
//     x'' = -x^(3/2) - alpha x^(1/4) x',   x(0) = 0, x'(0) = 1,
// which holds no v0: the restitution e = -x'(end) depends on alpha alone, and the
// duration is t_c = s_c(alpha) (m / k)^(2/5) v0^(-1/5). The force never pulls: the
// contact ends when f = 0 (x^(5/4) + alpha x' = 0), before x returns to 0.
// Without damping s_c(0) = 2 (5/4)^(2/5) (2/5) B(2/5, 1/2) = 3.2180 (Hertz 1882),
// i.e. t_c = 2.8683 (m^2 / (E*^2 R* v0))^(1/5) with k = 4/3 E* sqrt(R*).
// Here the ODE is integrated by RK4 at 1e4 steps per unit time (against 1e6
// steps: e within 3e-9, s_c within 3e-7) and alpha(e) is found by bisection.
#pragma once

namespace bedload::plugins {

struct TsujiCollision {
  double restitution;  // e
  double duration;     // s_c: t_c in units of (m / k)^(2/5) v0^(-1/5)
};

// e and s_c for a damping constant alpha >= 0.
TsujiCollision tsujiCollision(double alpha);
// The alpha whose collision has restitution e in (0, 1].
double tsujiDampingForRestitution(double restitution);

}  // namespace bedload::plugins
