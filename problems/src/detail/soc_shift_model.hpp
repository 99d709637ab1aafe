// The dp::Model hooks InverseState and StateIncrement of the SOC problems (parallel, series,
// power-split and fuel-cell HEVs): where the battery is constant (OCV and resistances of one
// point) and SOC is the only state, an input's SOC change, fuel and feasibility do not depend on
// the SOC, so the next SOC is x + change and the one before x_next - change (exact, for the
// boundary-line method). Each model only says when that holds.
#pragma once

#include <cstdint>

#include "dpem/dp/model.hpp"

namespace dpem::problems::detail {

class SocShiftModel : public dp::Model {
 public:
  // x = x_next - change, NaN where infeasible (InverseSocShift); false where the shift does not
  // hold.
  bool InverseState(const dp::Stage& stage, const dp::InputSet& inputs, const double* stage_values,
                    const double* x_next, double* const* x) const final;
  // The change, the fuel and the feasibility (SocStateIncrement); false where the shift does not
  // hold.
  bool StateIncrement(const dp::Stage& stage, const dp::InputSet& inputs,
                      const double* stage_values, double* increment, double* cost,
                      uint8_t* feasible) const final;

 protected:
  // Whether this instance's SOC shifts by the input's change alone: a constant battery and no
  // state beside the SOC. The stage values are the SOC problems' layout (soc_pairs.hpp).
  virtual bool SocShiftHolds() const = 0;
};

}  // namespace dpem::problems::detail
