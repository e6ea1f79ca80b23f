#include "bedload/data/profiles.hpp"

namespace bedload {

std::size_t Profiles::addColumn(std::string name, std::string unit) {
  columns_.push_back({std::move(name), std::move(unit), std::vector<double>(grid.count, 0.0)});
  return columns_.size() - 1;
}

const Profiles::Column* Profiles::find(std::string_view name) const {
  for (const auto& column : columns_)
    if (column.name == name) return &column;
  return nullptr;
}

void ProfileAverage::add(const Profiles& sample) {
  std::vector<const std::vector<double>*> columns;
  for (const auto& column : sample.columns()) columns.push_back(&column.values);
  add(columns);
}

void ProfileAverage::add(const std::vector<const std::vector<double>*>& columns) {
  if (sums_.empty())
    for (const auto* column : columns) sums_.emplace_back(column->size(), 0.0);
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t k = 0; k < columns[c]->size(); ++k) sums_[c][k] += (*columns[c])[k];
  ++samples_;
}

std::vector<double> ProfileAverage::mean(std::size_t column) const {
  std::vector<double> values = sums_.at(column);
  const double weight = samples_ == 0 ? 0.0 : 1.0 / static_cast<double>(samples_);
  for (double& value : values) value *= weight;
  return values;
}

}  // namespace bedload
