// The solution in DPM's shapes: res (DPM's out: X, U, C, I and the model's signals) and dyn (the
// cost-to-go maps and the boundary lines).
#pragma once

#include <mex.h>

#include "dpem/dp/problem.hpp"
#include "dpem/dp/solution.hpp"
#include "function_model.hpp"
#include "mx_values.hpp"

namespace dpem::dpm {

// res.X{i} (1 x N+1), res.U{j}, res.C{1}, res.I and one field per signal (1 x N); besides DPM's,
// res.status, res.message, res.cost (J, the terminal cost included) and res.stats (time in the
// model's calls, in the adapter's copies and in the solver).
MxPtr ResultStruct(const dp::Problem& problem, const dp::Solution& solution,
                   const FunctionModel& model, double solve_seconds);

// dyn.Jo{1}: the cost-to-go of every stage (points x N+1, points the grid's nodes in Octave's and
// MATLAB's order, reshaped to [Nx{1} .. Nx{n} N+1] where it holds exactly the nodes) when it was
// stored; dyn.B.lo.Xo, dyn.B.hi.Xo (and .Jo): the boundary lines, stages 1..N+1.
MxPtr DynStruct(const dp::Problem& problem, const dp::Solution& solution);

}  // namespace dpem::dpm
