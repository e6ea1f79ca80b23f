// Bytes an array holds (its capacity, not its size), for the memory figures
// of `tools/bench` (DemEngine::memoryBytes).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace bedload {

template <class T>
std::size_t heldBytes(const std::vector<T>& values) {
  return values.capacity() * sizeof(T);
}

template <class Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
std::size_t heldBytes(const Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>& matrix) {
  return static_cast<std::size_t>(matrix.size()) * sizeof(Scalar);
}

// The sum over several arrays.
template <class... Arrays>
std::size_t heldBytes(const Arrays&... arrays)
  requires(sizeof...(Arrays) > 1)
{
  return (heldBytes(arrays) + ...);
}

}  // namespace bedload
