// A plain 3-vector for the contact kernel's force functions.
//
// Eigen's fixed-size 3-vectors compile some of their arithmetic to SSE
// intrinsics on two of the three components; inside a loop over contacts those
// intrinsics stop GCC from vectorising the loop itself (one contact per SIMD
// lane). Vec3 is three doubles and inline arithmetic only, which the compiler
// keeps in registers and vectorises across loop iterations.
#pragma once

#include <cstddef>

namespace bedload {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  // Components 3 i, 3 i + 1, 3 i + 2 of an array of 3-vectors (an Eigen::Matrix3Xd's data).
  [[gnu::always_inline]] static Vec3 at(const double* values, std::ptrdiff_t i) {
    return {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
  }
};

[[gnu::always_inline]] inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[gnu::always_inline]] inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
[[gnu::always_inline]] inline Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
[[gnu::always_inline]] inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
[[gnu::always_inline]] inline Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
[[gnu::always_inline]] inline Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
[[gnu::always_inline]] inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[gnu::always_inline]] inline double squaredNorm(const Vec3& a) { return dot(a, a); }
[[gnu::always_inline]] inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace bedload
