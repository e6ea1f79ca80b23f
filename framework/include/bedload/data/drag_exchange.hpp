// The momentum exchange between the grains and the 1-D fluid (port type
// "drag_exchange"), per fluid cell. The fluid-forces stage fills it at the end
// of each of its sampling periods (every DEM step by default); the fluid drains
// it when it solves and leaves what it removed beyond the grains' momentum as a
// correction that the forces stage hands to the grains at its next step. What
// the grains received in a sampling period that is not over yet is held back
// and reaches the fluid at its next solve. Together: momentum given to the
// grains, less what is held back, equals momentum taken from the fluid, to
// rounding (see the ledger).
#pragma once

#include <string_view>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"

namespace bedload {

class BEDLOAD_API DragExchange : public PortData {
 public:
  static constexpr std::string_view type_name = "drag_exchange";
  std::string_view typeName() const override { return type_name; }

  double area = 0.0;                     // horizontal area of the box (m^2)
  std::vector<double> solid_fraction;    // phi of each cell at the last DEM step
  std::vector<double> momentum;          // x-momentum given to the grains since the last solve (N s)
  std::vector<double> drag_coefficient;  // time integral of sum_p w_pk beta_p since then (kg)
  std::vector<double> correction;        // x-momentum the fluid removed beyond `momentum`, owed to the grains (N s)
  double elapsed = 0.0;                  // time since the last solve (s)
  // Ledger (N s): all x-momentum the grains received from drag, and all the fluid lost to it.
  double given_total = 0.0;
  double removed_total = 0.0;
  double held_back = 0.0;  // x-momentum the grains received that is not in `momentum` yet (N s)

  void resize(std::size_t cells);
  double pendingCorrection() const;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in) override;
};

}  // namespace bedload
