// The end of a series' initial transient by the marginal standard error rule
// (MSER, White 1997; MSER-m of White, Cobb & Spratt 2000 on batch means):
// for batch means x_1 ... x_n, the truncation d* minimises over d <= n / 2
//     MSER(d) = sum_{i > d} (x_i - mean_d)^2 / (n - d)^2,
// mean_d the mean of x_{d+1} ... x_n: it drops the leading batches as long as
// that narrows the confidence interval of the mean of the rest, i.e. while they
// bias it more than their removal costs in sample size. A stationary series
// gives d* near 0; a series still drifting at its half gives d* = n / 2 (the
// transient may be longer than the series).
#pragma once

#include <cstddef>
#include <vector>

namespace bedload::plugins {

// d*: how many leading batch means belong to the transient (0 for fewer than 4 means).
std::size_t mserTruncation(const std::vector<double>& batch_means);

}  // namespace bedload::plugins
