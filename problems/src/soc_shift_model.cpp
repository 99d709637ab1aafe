#include "detail/soc_shift_model.hpp"

#include "detail/soc_pairs.hpp"

namespace dpem::problems::detail {

bool SocShiftModel::InverseState(const dp::Stage&, const dp::InputSet& inputs,
                                 const double* stage_values, const double* x_next,
                                 double* const* x) const {
  if (!SocShiftHolds()) return false;
  InverseSocShift(inputs, stage_values, x_next, x);
  return true;
}

bool SocShiftModel::StateIncrement(const dp::Stage&, const dp::InputSet& inputs,
                                   const double* stage_values, double* increment, double* cost,
                                   uint8_t* feasible) const {
  if (!SocShiftHolds()) return false;
  SocStateIncrement(inputs, stage_values, increment, cost, feasible);
  return true;
}

}  // namespace dpem::problems::detail
