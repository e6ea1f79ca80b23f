#include "bedload/data/time_series.hpp"

#include <stdexcept>

#include "bedload/io/state_archive.hpp"

namespace bedload {

void TimeSeries::appendRow(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error("time series row has " + std::to_string(row.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  for (std::size_t i = 0; i < row.size(); ++i) columns_[i].values.push_back(row[i]);
}

void TimeSeries::saveState(const StateWriter& out) const {
  for (const auto& column : columns_) out.put(column.name, column.values);
}

void TimeSeries::restoreState(const StateReader& in) {
  for (auto& column : columns_) in.get(column.name, column.values);
}

}  // namespace bedload
