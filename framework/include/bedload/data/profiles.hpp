// Vertical profiles on horizontal slices, the cells of a Grid1D: a common axis
// of slice centres and named columns with units (phi, vx, pressure_p, ...).
// Averagers provide them through a port (instantaneous values) and write their
// time averages under /profiles/ in profiles.h5.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/data/grid_1d.hpp"

namespace bedload {

class BEDLOAD_API Profiles : public PortData {
 public:
  static constexpr std::string_view type_name = "profiles";
  std::string_view typeName() const override { return type_name; }

  struct Column {
    std::string name;
    std::string unit;
    std::vector<double> values;
  };

  Grid1D grid;  // the slices: the fluid's cells, or slices of a given thickness
  // Declares a column of `grid.cells()` zeros; returns its index.
  std::size_t addColumn(std::string name, std::string unit);
  std::vector<double>& values(std::size_t column) { return columns_[column].values; }
  const std::vector<Column>& columns() const { return columns_; }
  // The column of that name, or nullptr.
  const Column* find(std::string_view name) const;
  // The values of the columns (the grid and the columns are set up before the run).
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in) override;

 private:
  std::vector<Column> columns_;
};

// Running time average of a fixed set of columns (equal weight per sample):
// every column of a Profiles, or any vectors given in the same order each time.
class BEDLOAD_API ProfileAverage {
 public:
  void add(const Profiles& sample);
  void add(const std::vector<const std::vector<double>*>& columns);
  std::size_t samples() const { return samples_; }
  // Mean of column `column` over the samples added.
  std::vector<double> mean(std::size_t column) const;
  void save(const StateWriter& out) const;
  void restore(const StateReader& in);

 private:
  std::vector<std::vector<double>> sums_;
  std::size_t samples_ = 0;
};

}  // namespace bedload
