#include "quadrature.hpp"

#include <array>
#include <cmath>

namespace bedload::plugins {

namespace {

// Kronrod abscissae on [0, 1] (descending) and weights; the Gauss points are the odd ones.
constexpr std::array<double, 8> kNodes = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                          0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                          0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                          0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrod = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGauss = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                          0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
constexpr int kMaxDepth = 60;

struct Estimate {
  double kronrod, gauss;
};

Estimate rule(const std::function<double(double)>& f, double a, double b, int& evaluations) {
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  const double middle = f(centre);
  Estimate estimate{kKronrod[7] * middle, kGauss[3] * middle};
  for (std::size_t j = 0; j < 7; ++j) {
    const double pair = f(centre - half * kNodes[j]) + f(centre + half * kNodes[j]);
    estimate.kronrod += kKronrod[j] * pair;
    if (j % 2 == 1) estimate.gauss += kGauss[j / 2] * pair;
  }
  evaluations += 15;
  return {estimate.kronrod * half, estimate.gauss * half};
}

void refine(const std::function<double(double)>& f, double a, double b, double tolerance, int depth,
            QuadratureResult& result) {
  const Estimate estimate = rule(f, a, b, result.evaluations);
  const double error = std::abs(estimate.kronrod - estimate.gauss);
  if (error <= tolerance || depth >= kMaxDepth) {
    result.value += estimate.kronrod;
    result.error += error;
    return;
  }
  const double middle = 0.5 * (a + b);
  refine(f, a, middle, 0.5 * tolerance, depth + 1, result);
  refine(f, middle, b, 0.5 * tolerance, depth + 1, result);
}

}  // namespace

QuadratureResult integrateAdaptive(const std::function<double(double)>& f, double a, double b, double relative,
                                   double absolute) {
  QuadratureResult result;
  if (a == b) return result;
  // A first estimate sets the scale of the relative tolerance.
  const Estimate coarse = rule(f, a, b, result.evaluations);
  const double tolerance = std::max(absolute, relative * std::abs(coarse.kronrod));
  refine(f, a, b, tolerance, 0, result);
  return result;
}

}  // namespace bedload::plugins
