#include "bedload/data/time_series.hpp"

#include <stdexcept>

namespace bedload {

void TimeSeries::appendRow(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error("time series row has " + std::to_string(row.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  for (std::size_t i = 0; i < row.size(); ++i) columns_[i].values.push_back(row[i]);
}

}  // namespace bedload
