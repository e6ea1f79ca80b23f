#include "bedload/data/drag_exchange.hpp"

#include <numeric>

namespace bedload {

void DragExchange::resize(std::size_t cells) {
  for (auto* values : {&solid_fraction, &momentum, &drag_coefficient, &correction}) values->assign(cells, 0.0);
}

double DragExchange::pendingCorrection() const { return std::accumulate(correction.begin(), correction.end(), 0.0); }

}  // namespace bedload
