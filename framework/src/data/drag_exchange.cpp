#include "bedload/data/drag_exchange.hpp"

#include <numeric>

#include "bedload/io/state_archive.hpp"

namespace bedload {

void DragExchange::resize(std::size_t cells) {
  for (auto* values : {&solid_fraction, &momentum, &drag_coefficient, &correction}) values->assign(cells, 0.0);
}

double DragExchange::pendingCorrection() const { return std::accumulate(correction.begin(), correction.end(), 0.0); }

void DragExchange::saveState(const StateWriter& out) const {
  out.put("solid_fraction", solid_fraction);
  out.put("momentum", momentum);
  out.put("drag_coefficient", drag_coefficient);
  out.put("correction", correction);
  out.put("elapsed", elapsed);
  out.put("given_total", given_total);
  out.put("removed_total", removed_total);
  out.put("held_back", held_back);
}

void DragExchange::restoreState(const StateReader& in) {
  in.get("solid_fraction", solid_fraction);
  in.get("momentum", momentum);
  in.get("drag_coefficient", drag_coefficient);
  in.get("correction", correction);
  elapsed = in.getDouble("elapsed");
  given_total = in.getDouble("given_total");
  removed_total = in.getDouble("removed_total");
  held_back = in.has("held_back") ? in.getDouble("held_back") : 0.0;
}

}  // namespace bedload
