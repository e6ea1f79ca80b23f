// Building blocks of granular beds: a rough fixed bottom and loose lattices of
// spheres that gravity then packs (the "rain" of the paper's bed preparation).
//
// Layer rule (Chassagne et al. 2020): N layers of class i are the number of
// spheres that fill a height N d_i at phi_max,
//     count_i = phi_max L_x L_y N_i d_i / (pi d_i^3 / 6)   (rounded to the nearest integer).
//
// Random numbers come from std::mt19937_64, whose sequence the standard fixes,
// transformed here (not by std:: distributions, which differ between
// libraries), so a seed gives the same bed everywhere.
#pragma once

#include <cstdint>
#include <random>
#include <utility>

#include "bedload/data/particles.hpp"

namespace bedload {

// Uniform in [0, 1) from the top 53 bits.
double uniform01(std::mt19937_64& generator);

std::size_t layerCount(double packing_fraction, const PeriodicBox& box, double layers, double diameter);

// One fixed sphere of class `class_index` per cell of a square grid of pitch d
// (fitted to the box), centres at random heights in [z_base, z_base + d).
// Returns the height of the highest centre plus its radius.
double addRoughBottom(Particles& particles, int class_index, double z_base,
                                  std::mt19937_64& generator);

// `count` spheres of class `class_index` on a cubic lattice of pitch
// `spacing` d (> 1, fitted to the box) from height z_start upwards, each
// moved randomly by up to (spacing - 1) d / 2 so that none touch; when the
// last layer is not full, the empty sites are spread at random over all
// layers. Returns the height of the top of the lattice.
double addLooseLattice(Particles& particles, int class_index, std::size_t count, double z_start,
                                   double spacing, std::mt19937_64& generator);

// A bed of N_s layers of small over N_l layers of large spheres on a rough
// bottom of fixed spheres (the paper's bed before it is rained).
//
// The bottom's spheres have the diameter of the grains that rest on it (the
// small ones, or the large ones when the bed holds no small grain) unless
// `bottom_diameter` is given. A bottom of spheres smaller than the grains on
// it is nearly flat for them: 6 mm grains over fixed 3 mm spheres order into
// layers and slide at the base after ~10 s of bedload, Q_s* climbing to 11,
// where the same bed on a bottom of 6 mm spheres stays at rest below a few
// diameters with Q_s* steady at about 1.6 (docs/scene.md, "The rough bottom").
struct BedLayers {
  double d_small = 3.0e-3, d_large = 6.0e-3;
  double n_small_layers = 0.0, n_large_layers = 0.0;
  double density = 2500.0;
  double packing_fraction = 0.61;  // phi_max of the layer rule
  double lattice_spacing = 1.2;
  double bottom_diameter = 0.0;    // 0: that of the grains resting on the bottom

  double height() const { return n_small_layers * d_small + n_large_layers * d_large; }
  // Grains of each class by the layer rule in `box` (a residue of layers rounds to none).
  std::size_t smallCount(const PeriodicBox& box) const;
  std::size_t largeCount(const PeriodicBox& box) const;
  // All its spheres in `box` (bottom and both classes), as a real number: the size
  // of the bed before it is built, for any box (no integer to overflow).
  double plannedSpheres(const PeriodicBox& box) const;
  // Diameter of the fixed bottom's spheres in `box`: `bottom_diameter`, or d_small when
  // the box holds small grains, else d_large.
  double bottomDiameterIn(const PeriodicBox& box) const;
};

// Class indices of a bed's classes in a Particles (-1: class absent).
struct BedClasses {
  int bottom = -1, small = -1, large = -1;
};

// Declares the classes "bottom" (fixed), "small" and "large" (those with at least one
// grain in the box, so no class exists for a rounding residue of layers), each with
// the number of spheres placeLooseBed will add.
BedClasses addBedClasses(Particles& particles, const BedLayers& bed);
// Places the rough bottom from z = 0 and the loose lattices of small, then large,
// spheres above it; returns the number of mobile spheres of each class.
std::pair<std::size_t, std::size_t> placeLooseBed(Particles& particles, const BedLayers& bed,
                                                              const BedClasses& classes, std::mt19937_64& generator);

}  // namespace bedload
