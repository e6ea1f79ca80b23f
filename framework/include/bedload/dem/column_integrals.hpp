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

  // The cell holding height z (the bottom cell below the grid, the top cell above it).
  std::size_t cellAt(double z) const { return cellOf(z - middle_); }

  // Prefix moments of a profile (one value per cell), for integrate().
  struct Moments {
    std::array<std::vector<double>, 3> prefix;  // Q_j at the faces
    std::vector<double> value;                  // q_k
  };
  Moments moments(const std::vector<double>& profile) const;
  void moments(const std::vector<double>& profile, Moments& out) const;  // the same, into `out`'s storage

  // sum_k q_k V_k of a placed sphere.
  double integrate(const Moments& moments, const Placement& sphere) const;

  // out_k += sum over the added spheres of weight V_k; finish() adds them to
  // `out` and leaves the deposit empty, ready for the next sum.
  class Deposit {
   public:
    explicit Deposit(const ColumnIntegrals& column);
    void add(const Placement& sphere, double weight);
    void finish(std::vector<double>& out);

   private:
    const ColumnIntegrals& column_;
    std::array<std::vector<double>, 3> coefficient_steps_;  // difference arrays of s c_j
    std::vector<int> covering_steps_;  // of the number of spheres covering a cell wholly: none gives exact zeros
    std::vector<double> direct_;                            // the end cells' exact parts
  };

 private:
  std::size_t cellOf(double zeta) const;

  std::vector<double> faces_;  // relative heights
  double middle_;
  bool uniform_;
  double inverse_height_;
  std::array<std::vector<double>, 3> cell_moments_;  // int_cell zeta^j dzeta
};

}  // namespace bedload
