#include "restitution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bedload::plugins {

ClippedCollision clippedCollision(double zeta) {
  if (zeta < 1.0) {
    const double w = std::sqrt(1.0 - zeta * zeta);  // w / w0
    const double phase = std::atan2(2.0 * zeta * w, zeta * zeta - w * w);
    const double time = phase / w;
    return {std::exp(-zeta * time) * (zeta / w * std::sin(phase) - std::cos(phase)), time};
  }
  if (zeta == 1.0) return {std::exp(-2.0), 2.0};
  const double s = std::sqrt(zeta * zeta - 1.0);  // Omega / w0
  const double time = std::atanh(2.0 * zeta * s / (zeta * zeta + s * s)) / s;
  return {std::exp(-zeta * time) * (zeta / s * std::sinh(s * time) - std::cosh(s * time)), time};
}

double dampingRatioForRestitution(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("restitution must be in (0, 1]");
  if (restitution == 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (clippedCollision(hi).restitution > restitution) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-16 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clippedCollision(mid).restitution > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

// The engine's step (velocity Verlet, the dashpot on the predicted velocity)
// for the normal overlap alone, in units where m = k = 1 and v0 = 1; `force`
// is the clipped spring-dashpot force at the overlap and predicted velocity.
struct DiscreteContact {
  double overlap, velocity, acceleration;
  double h, damping;  // w0 dt, 2 zeta

  double force(double predicted_velocity) const {
    return overlap >= 0.0 ? std::max(0.0, overlap + damping * predicted_velocity) : 0.0;
  }
  // The force of the step that ends at `overlap` with the half-step velocity `half`.
  double finishStep(double half) {
    const double f = force(half + 0.5 * h * acceleration);
    acceleration = -f;
    velocity = half + 0.5 * h * acceleration;
    return f;
  }
};

}  // namespace

double discreteRestitution(double zeta, double h, double phase) {
  // The first step that touches: it started apart at speed v0 = 1 with no force.
  DiscreteContact contact{phase * h, 1.0, 0.0, h, 2.0 * zeta};
  double f = contact.finishStep(1.0);
  const long most_steps = 1000 + static_cast<long>(1000.0 / h);
  for (long step = 0; step < most_steps; ++step) {
    // Apart or unloaded and separating: the rebound speed stays.
    if (f == 0.0 && contact.velocity < 0.0) return -contact.velocity;
    const double half = contact.velocity + 0.5 * h * contact.acceleration;
    contact.overlap += h * half;
    f = contact.finishStep(half);
  }
  throw std::invalid_argument("the discrete collision did not end: the step w0 dt = " + std::to_string(h) +
                              " is too long for the damping ratio " + std::to_string(zeta));
}

double meanDiscreteRestitution(double zeta, double h) {
  double sum = 0.0;
  for (int k = 0; k < kImpactPhases; ++k) sum += discreteRestitution(zeta, h, (k + 0.5) / kImpactPhases);
  return sum / kImpactPhases;
}

double dampingRatioForRestitutionAtStep(double restitution, double h) {
  if (!(h > 0.0)) return dampingRatioForRestitution(restitution);
  if (!(restitution > 0.0 && restitution <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
  if (restitution == 1.0) return 0.0;
  // Bracket from the continuous ratio upwards; past the explicit dashpot's
  // stable range the mean restitution rises again instead of falling.
  double lo = 0.0, hi = dampingRatioForRestitution(restitution);
  double mean_hi = meanDiscreteRestitution(hi, h);
  while (mean_hi > restitution) {
    const double next = 1.25 * hi, mean_next = meanDiscreteRestitution(next, h);
    if (!(mean_next < mean_hi))
      throw std::invalid_argument("a restitution of " + std::to_string(restitution) +
                                  " cannot be reached at this step (w0 dt = " + std::to_string(h) +
                                  "): the dashpot would be unstable; use a shorter time step");
    lo = hi, hi = next, mean_hi = mean_next;
  }
  for (int i = 0; i < 100 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (meanDiscreteRestitution(mid, h) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace bedload::plugins
