// The kernel floor: the bare interpolate-add-minimize sweep of a one-state DP over precomputed
// next states and stage costs, with no feasibility rules, no model and no bookkeeping. The limit
// that the full backward sweep is compared against.
#pragma once

#include "dpem/dp/problem.hpp"

namespace dpem::bench {

// Evaluates the problem's model once at a stage of high demand for every (node, input) pair, then
// times num_stages sweeps J_k(x) = min_u [ g(x, u) + J_k+1(f(x, u)) ] over those arrays with
// linear interpolation on the (uniform) state axis. Returns the seconds of the sweeps.
double KernelFloorSeconds(const dp::Problem& problem, int threads);

// The same sweeps through the solver's own fast-path kernel (dp's internal UniformValues: the
// feasibility mask, the state bounds, NaN costs, the snapping at cell edges and the first-index
// tie rule), still over precomputed arrays: full / this is what the model and the bookkeeping
// cost, this / KernelFloorSeconds what the rules cost.
double KernelWithRulesSeconds(const dp::Problem& problem, int threads);

// The floor of a one-state problem whose next state depends on the state through a battery: the
// bare interpolate-add-minimize sweep where each pair's next SOC comes from an inline
// internal-resistance battery with SOC-dependent OCV and resistance (affine in the SOC, once per
// node), I = (U - sqrt(U^2 - 4 R P)) / (2 R) and SOC_k+1 = SOC - h I / Q_0 (a sqrt and a
// division per pair, infeasible where U^2 < 4 R P). The pairs' battery powers and fuel are the
// problem's stage values 0 and 1 (the SOC problems' layout with a SOC-dependent battery) at a
// stage of high demand; no other rules. Returns the seconds of the num_stages sweeps.
double InlineBatteryFloorSeconds(const dp::Problem& problem, int threads);

}  // namespace dpem::bench
