// Time series produced by a stage (one row per sample, named columns with
// units), written by the `series_writer` post-processor under /series/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"

namespace bedload {

class BEDLOAD_API TimeSeries : public PortData {
 public:
  static constexpr std::string_view type_name = "time_series";
  std::string_view typeName() const override { return type_name; }

  struct Column {
    std::string name;
    std::string unit;
    std::vector<double> values;
  };

  // Declares the columns once, before the first row.
  void addColumn(std::string name, std::string unit) { columns_.push_back({std::move(name), std::move(unit), {}}); }
  // One value per column, in declaration order.
  void appendRow(const std::vector<double>& row);
  const std::vector<Column>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().values.size(); }
  // All rows so far, by column name.
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in) override;

 private:
  std::vector<Column> columns_;
};

}  // namespace bedload
