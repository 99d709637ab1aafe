// A dp::Model whose dynamics are a function written in Octave or MATLAB, with DPM's calling
// convention, called through the MEX API (mexCallMATLAB via mex_host.hpp):
//
//   [X, C, I, out] = model(inp, par)
//
// inp.X{i} and inp.U{j} hold one entry per (x, u) pair, inp.W{i} the stage's
// exogenous values, inp.Ts the step; X{i} are the next states, C{1} the stage costs, I the
// infeasibility mask (nonzero: infeasible) and out a struct of signals, each with one entry per
// pair in any shape (or one for all). The pairs come as arrays of one column per state of the set
// and one row per input combination (DPM's are [Nx.. Nu..]; an element-wise model sees no
// difference), or as a column where the set is not so grouped. The function is called once
// per stage over all the stage's pairs (or blocks of them), from the calling thread only: the
// solver runs with one thread, since neither Octave's interpreter nor MATLAB's may be entered
// from another thread.
#pragma once

#include <mex.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dpem/dp/model.hpp"
#include "dpem/dp/problem.hpp"
#include "mx_values.hpp"

namespace dpem::dpm {

// Where the model spends the time of a solve, for the share of the Octave (MATLAB) code in it.
struct ModelStatistics {
  int64_t calls = 0;
  int64_t pairs = 0;
  // Inside mexCallMATLAB: the function itself, and Octave's (MATLAB's) conversion of the
  // arguments and results between mxArrays and its own values.
  double seconds = 0.0;
  // Copying the pairs into mxArrays and the outputs back (the adapter's share of dpem's).
  double convert_seconds = 0.0;
};

class FunctionModel final : public dp::Model {
 public:
  // `function` and `parameters` are the MEX function's arguments (prhs), alive for the solve.
  FunctionModel(const mxArray* function, const mxArray* parameters, int num_states, int num_inputs,
                int num_stages);

  // Calls the model once, at stage 1 with x0 and the inputs' lower grid limits, to learn how many
  // outputs it has and which signals its fourth output holds (DPM calls its model before the
  // solve for the same reason). Errors name what is wrong.
  void Probe(const dp::Problem& problem);

  int num_states() const override { return num_states_; }
  int num_inputs() const override { return num_inputs_; }
  // The model's signals (a cell field F as F{1}, F{2}, ...), and last "I", the model's own
  // infeasibility mask, so that the result can give it stage by stage as DPM's out.I.
  std::vector<std::string> signal_names() const override;
  void Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const override;

  // The fields of the fourth output, in signal order: a numeric field (index -1) or entry
  // `index` of a cell field.
  struct SignalSource {
    std::string field;
    int index = -1;
  };
  const std::vector<SignalSource>& signal_sources() const { return signals_; }
  const ModelStatistics& statistics() const { return statistics_; }

 private:
  // What one call returned: [X, C, I, out], null where the function gave fewer.
  using Outputs = std::array<MxPtr, 4>;
  // The model at n pairs, given as arrays of `rows` rows (n / rows columns).
  Outputs Call(const dp::Stage& stage, int64_t n, int64_t rows, const double* const* x,
               const double* const* u, int outputs) const;
  std::string Where(const dp::Stage& stage) const;

  mxArray* function_;  // not owned; non-const as mexCallMATLAB takes its arguments
  mxArray* parameters_;
  int num_states_;
  int num_inputs_;
  int num_stages_;
  int outputs_ = 4;  // how many of [X, C, I, out] the function returns
  std::vector<SignalSource> signals_;
  mutable ModelStatistics statistics_;
  mutable std::vector<double> mask_;  // the mask I as doubles, one per pair
};

}  // namespace dpem::dpm
