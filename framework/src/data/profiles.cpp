#include "bedload/data/profiles.hpp"

#include "bedload/io/state_archive.hpp"

namespace bedload {

std::size_t Profiles::addColumn(std::string name, std::string unit) {
  columns_.push_back({std::move(name), std::move(unit), std::vector<double>(grid.cells(), 0.0)});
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

void Profiles::saveState(const StateWriter& out) const {
  for (const auto& column : columns_) out.put(column.name, column.values);
}

void Profiles::restoreState(const StateReader& in) {
  for (auto& column : columns_) in.get(column.name, column.values);
}

void ProfileAverage::save(const StateWriter& out) const {
  out.put("samples", static_cast<std::int64_t>(samples_));
  out.put("columns", static_cast<std::int64_t>(sums_.size()));
  for (std::size_t c = 0; c < sums_.size(); ++c) out.put("sum_" + std::to_string(c), sums_[c]);
}

void ProfileAverage::restore(const StateReader& in) {
  samples_ = static_cast<std::size_t>(in.getInt("samples"));
  sums_.resize(static_cast<std::size_t>(in.getInt("columns")));
  for (std::size_t c = 0; c < sums_.size(); ++c) in.get("sum_" + std::to_string(c), sums_[c]);
}

}  // namespace bedload
