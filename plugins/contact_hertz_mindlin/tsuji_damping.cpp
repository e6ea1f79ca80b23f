#include "tsuji_damping.hpp"

#include <cmath>
#include <stdexcept>

namespace bedload::plugins {

TsujiCollision tsujiCollision(double alpha) {
  constexpr double h = 1.0e-4;
  const auto acceleration = [alpha](double x, double v) {
    const double root = std::sqrt(std::sqrt(std::max(x, 0.0)));  // x^(1/4)
    return -root * (x * root + alpha * v);                       // -(x^(3/2) + alpha x^(1/4) x')
  };
  const auto force = [alpha](double x, double v) {  // f / x^(1/4): its sign is the force's
    return std::pow(std::max(x, 0.0), 1.25) + alpha * v;
  };
  double x = 0.0, v = 1.0, s = 0.0;
  while (true) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double nx = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double nv = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (nx <= 0.0) {  // the overlap closes in this step (no damping: the force ends with it)
      const double t = x / (x - nx);
      return {-(v + t * (nv - v)), s + t * h};
    }
    const double now = force(x, v), next = force(nx, nv);
    if (s > 0.0 && next <= 0.0) {  // the force reaches 0 in this step
      const double t = now / (now - next);
      return {-(v + t * (nv - v)), s + t * h};
    }
    x = nx, v = nv, s += h;
  }
}

double tsujiDampingForRestitution(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
  if (restitution == 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (tsujiCollision(hi).restitution > restitution) hi *= 2.0;
  for (int i = 0; i < 60 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tsujiCollision(mid).restitution > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace bedload::plugins
