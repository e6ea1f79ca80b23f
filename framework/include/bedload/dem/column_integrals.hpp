// Sums over the cells a sphere covers, without visiting the cells: the
// volume-weighted averages and deposits of slice_volumes.hpp in O(1) per
// sphere (O(log N) to find its end cells on a stretched grid).
//
// A sphere of radius r at height z0 has the cross-section
//     A(z) = pi (r^2 - (z - z0)^2) = c0 + c1 z + c2 z^2,
// so its volume in cell k is V_k = sum_j c_j int_{cell k, inside the sphere} z^j dz.
//   integrate:  sum_k q_k V_k = sum_j c_j [Q_j(hi) - Q_j(lo)] for a cell profile q,
//               Q_j(z) = int_bottom^z q z'^j dz' from prefix sums of the cells' moments;
//   deposit:    out_k += s V_k for many spheres: s c_j goes to the cells wholly
//               inside the sphere through difference arrays (one pass over the
//               cells at the end), the two end cells are integrated directly;
//               a cell no sphere covers gets exactly 0, not a rounding residue
//               (a weight sum of 1e-30 would turn a division into nonsense).
// Heights are measured from the middle of the grid to limit cancellation; the
// results equal the cell-by-cell sums to about 1e-12 relative.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "bedload/core/export.hpp"
#include "bedload/data/grid_1d.hpp"

namespace bedload {

class BEDLOAD_API ColumnIntegrals {
 public:
  explicit ColumnIntegrals(const Grid1D& grid);
  std::size_t cells() const { return faces_.size() - 1; }

  // Where a sphere lies on the grid, with the parts of its end cells and its
  // volume inside the grid: computed once per sphere and step, then used by
  // every sum (no cell search or cap formula after that).
  struct Placement {
    std::array<double, 3> c{};  // A(zeta) = c0 + c1 zeta + c2 zeta^2
    std::size_t first = 0, last = 0;  // its end cells
    double first_part = 0.0, last_part = 0.0;  // its volume in them
    double volume = 0.0;  // inside the grid; 0: wholly outside
  };
  Placement place(double z0, double r) const;

  // Prefix moments of a profile (one value per cell), for integrate().
  struct Moments {
    std::array<std::vector<double>, 3> prefix;  // Q_j at the faces
    std::vector<double> value;                  // q_k
  };
  Moments moments(const std::vector<double>& profile) const;

  // sum_k q_k V_k of a placed sphere (inline: called per sphere and step).
  double integrate(const Moments& moments, const Placement& sphere) const;

  // out[c]_k += sum over the added spheres of weight_c V_k, for `channels`
  // weights per sphere that share the sphere's geometry (one pass for them all).
  // finish() empties the deposit, which can then take the next spheres.
  class Deposit {
   public:
    explicit Deposit(const ColumnIntegrals& column, std::size_t channels = 1);
    std::size_t channels() const { return channels_; }
    // Inline (called per sphere and step): `Channels` must be channels().
    template <std::size_t Channels>
    void add(const Placement& sphere, const std::array<double, Channels>& weights);
    void add(const Placement& sphere, double weight) { add<1>(sphere, {weight}); }
    void finish(std::vector<double>* const* out);  // `channels` profiles
    void finish(std::vector<double>& out) { std::vector<double>* one = &out; finish(&one); }

   private:
    const ColumnIntegrals* column_;
    std::size_t channels_;
    std::vector<double> coefficient_steps_;  // difference arrays of s c_j, [face][channel][j]
    std::vector<int> covering_steps_;  // of the number of spheres covering a cell wholly: none gives exact zeros
    std::vector<double> direct_;       // the end cells' exact parts, [cell][channel]
  };

 private:
  std::size_t cellOf(double zeta) const;

  std::vector<double> faces_;  // relative heights
  double middle_;
  bool uniform_;
  double inverse_height_;
  std::array<std::vector<double>, 3> cell_moments_;  // int_cell zeta^j dzeta
};

inline double ColumnIntegrals::integrate(const Moments& moments, const Placement& sphere) const {
  if (sphere.volume <= 0.0) return 0.0;
  double sum = moments.value[sphere.first] * sphere.first_part + moments.value[sphere.last] * sphere.last_part;
  if (sphere.last > sphere.first + 1)  // the cells wholly inside, from the prefix moments
    for (std::size_t j = 0; j < 3; ++j)
      sum += sphere.c[j] * (moments.prefix[j][sphere.last] - moments.prefix[j][sphere.first + 1]);
  return sum;
}

template <std::size_t Channels>
void ColumnIntegrals::Deposit::add(const Placement& sphere, const std::array<double, Channels>& weights) {
  if (sphere.volume <= 0.0) return;
  double* first = &direct_[sphere.first * Channels];
  double* last = &direct_[sphere.last * Channels];
  for (std::size_t c = 0; c < Channels; ++c) {
    first[c] += weights[c] * sphere.first_part;
    last[c] += weights[c] * sphere.last_part;
  }
  if (sphere.last <= sphere.first + 1) return;
  double* rise = &coefficient_steps_[(sphere.first + 1) * Channels * 3];
  double* fall = &coefficient_steps_[sphere.last * Channels * 3];
  for (std::size_t c = 0; c < Channels; ++c)
    for (std::size_t j = 0; j < 3; ++j) {
      rise[3 * c + j] += weights[c] * sphere.c[j];
      fall[3 * c + j] -= weights[c] * sphere.c[j];
    }
  ++covering_steps_[sphere.first + 1];
  --covering_steps_[sphere.last];
}

}  // namespace bedload
