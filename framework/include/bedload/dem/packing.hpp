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

#include "bedload/core/export.hpp"
#include "bedload/data/particles.hpp"

namespace bedload {

// Uniform in [0, 1) from the top 53 bits.
BEDLOAD_API double uniform01(std::mt19937_64& generator);

BEDLOAD_API std::size_t layerCount(double packing_fraction, const PeriodicBox& box, double layers, double diameter);

// One fixed sphere of class `class_index` per cell of a square grid of pitch d
// (fitted to the box), centres at random heights in [z_base, z_base + d).
// Returns the height of the highest centre plus its radius.
BEDLOAD_API double addRoughBottom(Particles& particles, int class_index, double z_base,
                                  std::mt19937_64& generator);

// `count` spheres of class `class_index` on a cubic lattice of pitch
// `spacing` d (> 1, fitted to the box) from height z_start upwards, each
// moved randomly by up to (spacing - 1) d / 2 so that none touch; when the
// last layer is not full, the empty sites are spread at random over all
// layers. Returns the height of the top of the lattice.
BEDLOAD_API double addLooseLattice(Particles& particles, int class_index, std::size_t count, double z_start,
                                   double spacing, std::mt19937_64& generator);

}  // namespace bedload
