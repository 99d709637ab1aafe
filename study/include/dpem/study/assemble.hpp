// The pieces every run is assembled from, in one place for the command line, Python and sweeps:
// a cycle by name or file, the problem built on it, and the controllers on offer.
#pragma once

#include <string>

#include "dpem/controllers/registry.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::study {

// A cycle by name, data: path, CSV or MAT file (models::LoadCycle), `mat_vars` choosing a MAT
// file's variables ("speed=V_z,time=T_z"); RunError otherwise.
models::Cycle LoadCycle(const std::string& spec, const std::string& mat_vars = "");

// The problem on the cycle; RunError for inconsistent parameters or maps.
dp::Problem BuildOrThrow(const problems::PowertrainProblem& problem, const models::Cycle& cycle,
                         const problems::GridSettings& grids);

// The built-in controllers, and the stochastic DP trained on `train_cycles` (comma-separated)
// when SuiteSparse was found (RunError for training cycles without it).
controllers::ControllerRegistry CompareRegistry(const std::string& train_cycles);
// The same for cycles at hand (empty: the stochastic DP trains on the compared cycle), recorded
// as `names`; `option` is the front end's name for the training cycles, for the message
// without SuiteSparse.
controllers::ControllerRegistry CompareRegistry(std::vector<models::Cycle> training,
                                                const std::string& names,
                                                const std::string& option);

// The controllers a run file may configure: the built-in ones and the stochastic DP's.
controllers::ControllerRegistry RunFileRegistry();

}  // namespace dpem::study
