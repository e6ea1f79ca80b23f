#include "bedload/interfaces/contact_law.hpp"

#include <algorithm>

namespace bedload {

namespace {

template <class Matrix>
void appendZeroColumn(Matrix& matrix, std::size_t count) {
  const auto n = static_cast<Eigen::Index>(count);
  if (matrix.cols() < n) matrix.conservativeResize(matrix.rows(), std::max<Eigen::Index>(n, 2 * matrix.cols()));
  matrix.col(n - 1).setZero();
}

}  // namespace

void ContactPairs::resizeUnset(std::size_t count) {
  first.resize(count);
  second.resize(count);
  shift_x.resize(count);
  shift_y.resize(count);
  loaded.resize(count);
  // The matrices keep spare columns: they are reallocated only to grow, with an eighth to spare.
  const auto columns = static_cast<Eigen::Index>(count);
  if (history.cols() < columns) history.resize(history.rows(), columns + columns / 8);
  if (force.cols() < columns) force.resize(3, columns + columns / 8);
}

void WallContacts::push(std::int32_t i, std::int32_t w) {
  particle.push_back(i);
  wall.push_back(w);
  appendZeroColumn(history, particle.size());
  appendZeroColumn(force, particle.size());
}

void ContactStatistics::merge(const ContactStatistics& other) {
  touching += other.touching;
  elastic_energy += other.elastic_energy;
  max_overlap = std::max(max_overlap, other.max_overlap);
  if (other.max_overlap_ratio > max_overlap_ratio) {
    max_overlap_ratio = other.max_overlap_ratio;
    max_overlap_particle = other.max_overlap_particle;
  }
}

}  // namespace bedload
