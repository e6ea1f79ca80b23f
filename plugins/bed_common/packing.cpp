#include "bedload/beds/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bedload {

namespace {

// Sites of a grid of pitch `pitch` along `length` (at least one), as a real number: no overflow for any box.
double sitesAlong(double length, double pitch) { return std::max(1.0, std::floor(length / pitch)); }

// The layer rule, unrounded: spheres of `diameter` filling `layers` diameters of `box` at `packing_fraction`.
double layerSpheres(double packing_fraction, const PeriodicBox& box, double layers, double diameter) {
  const double volume = std::numbers::pi * diameter * diameter * diameter / 6.0;
  return packing_fraction * box.area() * layers * diameter / volume;
}

// Fisher-Yates with the project's own transform of the generator.
template <class T>
void shuffle(std::vector<T>& values, std::mt19937_64& generator) {
  for (std::size_t i = values.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(uniform01(generator) * static_cast<double>(i));
    std::swap(values[i - 1], values[std::min(j, i - 1)]);
  }
}

}  // namespace

double uniform01(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

std::size_t layerCount(double packing_fraction, const PeriodicBox& box, double layers, double diameter) {
  return static_cast<std::size_t>(std::llround(layerSpheres(packing_fraction, box, layers, diameter)));
}

double addRoughBottom(Particles& particles, int class_index, double z_base, std::mt19937_64& generator) {
  const double d = particles.classes.at(static_cast<std::size_t>(class_index)).diameter;
  const int nx = static_cast<int>(sitesAlong(particles.box.length_x, d));
  const int ny = static_cast<int>(sitesAlong(particles.box.length_y, d));
  const double hx = particles.box.length_x / nx, hy = particles.box.length_y / ny;
  Eigen::Matrix3Xd centres(3, nx * ny);
  double top = z_base;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double z = z_base + d * uniform01(generator);
      centres.col(iy * nx + ix) = Eigen::Vector3d((ix + 0.5) * hx, (iy + 0.5) * hy, z);
      top = std::max(top, z);
    }
  }
  particles.addMany(class_index, centres);
  return top + 0.5 * d;
}

double addLooseLattice(Particles& particles, int class_index, std::size_t count, double z_start, double spacing,
                       std::mt19937_64& generator) {
  if (!(spacing > 1.0)) throw std::invalid_argument("lattice spacing must exceed one diameter");
  const double d = particles.classes.at(static_cast<std::size_t>(class_index)).diameter;
  const int nx = static_cast<int>(sitesAlong(particles.box.length_x, spacing * d));
  const int ny = static_cast<int>(sitesAlong(particles.box.length_y, spacing * d));
  const double hx = particles.box.length_x / nx, hy = particles.box.length_y / ny, hz = spacing * d;
  const std::size_t per_layer = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  const std::size_t layers = (count + per_layer - 1) / per_layer;
  std::vector<std::size_t> sites(layers * per_layer);
  for (std::size_t s = 0; s < sites.size(); ++s) sites[s] = s;
  shuffle(sites, generator);
  sites.resize(count);
  std::sort(sites.begin(), sites.end());  // the empty sites are spread at random over the layers
  const double jitter = 0.5 * (std::min({hx, hy, hz}) - d);
  Eigen::Matrix3Xd centres(3, static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t s = sites[k];
    const auto ix = static_cast<double>(s % static_cast<std::size_t>(nx));
    const auto iy = static_cast<double>((s / static_cast<std::size_t>(nx)) % static_cast<std::size_t>(ny));
    const auto iz = static_cast<double>(s / per_layer);
    Eigen::Vector3d offset;
    for (int a = 0; a < 3; ++a) offset[a] = jitter * (2.0 * uniform01(generator) - 1.0);
    centres.col(static_cast<Eigen::Index>(k)) =
        Eigen::Vector3d((ix + 0.5) * hx, (iy + 0.5) * hy, z_start + (iz + 0.5) * hz) + offset;
  }
  particles.addMany(class_index, centres);
  return z_start + static_cast<double>(layers) * hz;
}

std::size_t BedLayers::smallCount(const PeriodicBox& box) const {
  return layerCount(packing_fraction, box, n_small_layers, d_small);
}

std::size_t BedLayers::largeCount(const PeriodicBox& box) const {
  return layerCount(packing_fraction, box, n_large_layers, d_large);
}

double BedLayers::plannedSpheres(const PeriodicBox& box) const {
  const double bottom = bottomDiameterIn(box);
  return sitesAlong(box.length_x, bottom) * sitesAlong(box.length_y, bottom) +
         layerSpheres(packing_fraction, box, n_small_layers, d_small) +
         layerSpheres(packing_fraction, box, n_large_layers, d_large);
}

double BedLayers::bottomDiameterIn(const PeriodicBox& box) const {
  if (bottom_diameter > 0.0) return bottom_diameter;
  return smallCount(box) > 0 ? d_small : d_large;
}

BedClasses addBedClasses(Particles& particles, const BedLayers& bed) {
  BedClasses classes;
  const PeriodicBox& box = particles.box;
  const double bottom = bed.bottomDiameterIn(box);
  const auto bottom_count = static_cast<std::size_t>(sitesAlong(box.length_x, bottom) * sitesAlong(box.length_y, bottom));
  classes.bottom = particles.addClass({"bottom", bottom, bed.density, true, bottom_count});
  if (const std::size_t count = bed.smallCount(box); count > 0)
    classes.small = particles.addClass({"small", bed.d_small, bed.density, false, count});
  if (const std::size_t count = bed.largeCount(box); count > 0)
    classes.large = particles.addClass({"large", bed.d_large, bed.density, false, count});
  return classes;
}

std::pair<std::size_t, std::size_t> placeLooseBed(Particles& particles, const BedLayers& bed,
                                                  const BedClasses& classes, std::mt19937_64& generator) {
  double top = addRoughBottom(particles, classes.bottom, 0.0, generator);
  const auto place = [&](int class_index, std::size_t count) -> std::size_t {
    if (class_index < 0) return 0;
    top = addLooseLattice(particles, class_index, count, top, bed.lattice_spacing, generator);
    return count;
  };
  const std::size_t small = place(classes.small, bed.smallCount(particles.box));
  const std::size_t large = place(classes.large, bed.largeCount(particles.box));
  return {small, large};
}

}  // namespace bedload
