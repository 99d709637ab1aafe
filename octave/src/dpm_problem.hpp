// DPM's grd and prb structs as a dp::Problem (all but the model, which needs them first).
#pragma once

#include <mex.h>

#include "dpem/dp/problem.hpp"
#include "dpm_options.hpp"

namespace dpem::dpm {

// Reads grd (Nx, Xn, Nu, Un, X0, XN) and prb (N, Ts, W, N0) into a problem without a model, and
// settles what of the options needs the grid (InputType, gN, Tol, the block size). Errors name
// the field ("grd.Xn{2}.lo").
dp::Problem ParseProblem(const mxArray* grd, const mxArray* prb, DpmOptions& options);

}  // namespace dpem::dpm
