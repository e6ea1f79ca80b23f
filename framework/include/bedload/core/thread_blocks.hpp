// The contiguous, ordered split of a loop between the threads of an OpenMP
// parallel region: thread t of T takes items [count t / T, count (t + 1) / T).
// Partial results kept per block and combined in block order give the same
// values run to run for a given thread count.
#pragma once

#include <omp.h>

#include <cstddef>

namespace bedload {

struct ItemRange {
  std::size_t begin = 0, end = 0;
  std::size_t size() const { return end - begin; }
};

// The calling thread's share of `count` items (inside a parallel region).
inline ItemRange threadShare(std::size_t count) {
  const auto thread = static_cast<std::size_t>(omp_get_thread_num());
  const auto threads = static_cast<std::size_t>(omp_get_num_threads());
  return {count * thread / threads, count * (thread + 1) / threads};
}

}  // namespace bedload
