#include "transient.hpp"

#include <limits>

namespace bedload::plugins {

std::size_t mserTruncation(const std::vector<double>& batch_means) {
  const std::size_t n = batch_means.size();
  if (n < 4) return 0;
  // Suffix sums, from the end back to n / 2, give each MSER(d) in O(1).
  double sum = 0.0, sum_squares = 0.0, best = std::numeric_limits<double>::infinity();
  std::size_t best_d = 0;
  for (std::size_t d = n; d-- > 0;) {
    sum += batch_means[d];
    sum_squares += batch_means[d] * batch_means[d];
    if (d > n / 2) continue;
    const auto kept = static_cast<double>(n - d);
    const double statistic = (sum_squares - sum * sum / kept) / (kept * kept);
    if (statistic <= best) {  // ties: the earlier truncation
      best = statistic;
      best_d = d;
    }
  }
  return best_d;
}

}  // namespace bedload::plugins
