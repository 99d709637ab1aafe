// Curve evaluation over arrays into caller-owned buffers, with a fast path for constant curves
// (the common case of the Willans parameters), so that the hot methods neither allocate nor
// search breakpoints needlessly.
#pragma once

#include "dpem/models/array_ref.hpp"
#include "dpem/models/arrays.hpp"
#include "dpem/models/curve.hpp"

namespace dpem::models::detail {

inline bool IsConstant(const Curve& curve) { return curve.x().size() == 1; }

inline void EvaluateInto(const Curve& curve, const ConstArrayRef& x, ArrayRef y) {
  if (IsConstant(curve)) {
    y.setConstant(curve.y().front());
    return;
  }
  Lookup1D(curve.axis(), curve.y().data(), x, y);
}

}  // namespace dpem::models::detail
