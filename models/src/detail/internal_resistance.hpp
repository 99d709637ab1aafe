// The power-to-current solution of a source with an open-circuit voltage U and an internal
// resistance R (battery, supercapacitor; Guzzella & Sciarretta ch. 4): the terminal power is
// P = U I - R I^2, so
//   I = (U - sqrt(U^2 - 4 R P)) / (2 R),  and I = P / U for R = 0.
// The book's form is computed as (U - sqrt(U^2 - 4 R P)) * (0.5 / R): once 0.5 / R is known (per
// state where U and R depend on the SOC) a pair costs a square root and no division, which is
// what the solver's SOC-table fast path needs (the divider is the bottleneck of that loop). The
// cancellation at small |P| costs relative accuracy there, not absolute: the error in I is about
// ulp(U) / (2 R), 1e-13 A for a 300 V pack, 1e-17 in the SOC of a step. The alternative form
// 2 P / (U + sqrt(...)) has no cancellation but a division per pair. P = 0 gives I = 0 exactly
// (sqrt(U * U) = U in IEEE arithmetic). There is no real root when U^2 < 4 R P: the power exceeds
// the source's maximum U^2 / (4 R). There the current is set to that of maximum power, U / (2 R)
// (the value at the boundary, so the result stays finite and continuous), and the point is
// flagged.
#pragma once

#include <Eigen/Core>

namespace dpem::models::detail {

// ocv > 0 everywhere (the callers validate it), r >= 0; all arguments are Eigen array
// expressions of one size. `current` and `solvable` are written.
template <typename Ocv, typename Resistance, typename Power, typename Current, typename Solvable>
void SolveInternalResistance(const Ocv& ocv, const Resistance& r, const Power& power,
                             Current& current, Solvable& solvable) {
  // The discriminant goes into `current` first, so that it is computed once.
  current = ocv.square() - 4.0 * r * power;
  solvable = current >= 0.0;
  current = solvable.select(
      (r > 0.0).select((ocv - current.max(0.0).sqrt()) * (0.5 / r), power / ocv), ocv / (2.0 * r));
}

}  // namespace dpem::models::detail
