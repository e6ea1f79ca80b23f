#include "bedload/interfaces/velocity_fluctuation.hpp"

#include <cmath>
#include <numbers>

namespace bedload {

namespace {

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijection of 64-bit words
// whose outputs for consecutive inputs pass BigCrush.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in (0, 1) from the top 53 bits.
double openUniform(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

}  // namespace

std::array<double, 3> eddyNormals(std::uint64_t seed, std::int64_t grain, std::int64_t draw) {
  const std::uint64_t key =
      mix(mix(mix(seed) ^ static_cast<std::uint64_t>(grain)) ^ static_cast<std::uint64_t>(draw));
  double uniform[4];
  for (std::uint64_t k = 0; k < 4; ++k) uniform[k] = openUniform(mix(key + k));
  const double radius_a = std::sqrt(-2.0 * std::log(uniform[0])), radius_b = std::sqrt(-2.0 * std::log(uniform[2]));
  const double angle_a = 2.0 * std::numbers::pi * uniform[1], angle_b = 2.0 * std::numbers::pi * uniform[3];
  return {radius_a * std::cos(angle_a), radius_a * std::sin(angle_a), radius_b * std::cos(angle_b)};
}

}  // namespace bedload
