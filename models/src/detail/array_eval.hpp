// Evaluation of curves and maps into caller-owned buffers (no temporaries), and the size checks
// of the array methods.
#pragma once

#include <stdexcept>
#include <string>

#include "dpem/models/array_ref.hpp"
#include "dpem/models/curve.hpp"
#include "dpem/models/map2d.hpp"

namespace dpem::models::detail {

inline void EvaluateCurve(const Curve& curve, const ConstArrayRef& x, ArrayRef y) {
  Lookup1D(curve.axis(), curve.y().data(), x, y);
}

inline void EvaluateMap(const Map2D& map, const ConstArrayRef& x, const ConstArrayRef& y,
                        ArrayRef z) {
  Lookup2D(map.x_axis(), map.y_axis(), map.values().data(), x, y, z);
}

// Array arguments of one call must have one entry per operating point; a mismatch is a
// programming error, not bad data.
inline void RequireSameSize(Eigen::Index expected, Eigen::Index actual, const char* what) {
  if (expected != actual) {
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(expected) +
                                " entries, got " + std::to_string(actual));
  }
}

}  // namespace dpem::models::detail
