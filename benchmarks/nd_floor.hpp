// Floors and a naive reference for the multi-state classes: what the machine allows for the
// interpolate-add-minimize of a DP with continuous and discrete states and the level set, and a
// plain nested-loop solver for a generic 2-state problem with a final box.
#pragma once

#include <cstdint>
#include <vector>

#include "dpem/dp/problem.hpp"

namespace dpem::bench {

// The bare multi-state sweep, four inputs per SIMD step: next states x + shift[u] on the
// continuous states (uniform axes, clamped to the grid, no feasibility, no NaN) and next labels
// label[u] on the discrete ones, multilinear interpolation of J and V in the same cell, stage
// cost cost[u], the level-set choice (least J + g among V <= 0, else least V). The shifts, labels
// and costs are those of the problem's model at one node of a stage of high demand (a
// constant-shift model). Times num_stages sweeps over all nodes with `threads` threads; returns the
// seconds.
double MultiStateFloorSeconds(const dp::Problem& problem, int threads);

// A generic 2-state problem with a final box: x0' = x0 + h (0.5 x1 + 0.5 u0),
// x1' = x1 + h (u1 - 0.4 x1 x0), g = h (u0^2 + u1^2 + (x0 - 0.3)^2), u0, u1 in [-1, 1] on
// `input_points` points each, x0, x1 in [0, 1] on `nodes` points each, final box
// x0 in [0.70, 0.72], x1 in [0.20, 0.25].
struct GenericTwoState {
  int nodes = 51;
  int input_points = 21;
  int stages = 200;
  double h = 0.05;
  dp::Problem Make() const;
};

// The naive reference for GenericTwoState: nested loops over stages, nodes and inputs, the model
// inline, bilinear interpolation of J and V, the level-set rule; one thread, no SIMD. Returns
// J_0 at the problem's initial state (interpolated) and the seconds of the sweep.
struct NaiveResult {
  double seconds = 0.0;
  double cost_to_go_initial = 0.0;
};
NaiveResult NaiveGenericSolve(const GenericTwoState& problem);

}  // namespace dpem::bench
