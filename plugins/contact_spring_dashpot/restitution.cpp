#include "restitution.hpp"

#include <cmath>
#include <stdexcept>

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

}  // namespace bedload::plugins
