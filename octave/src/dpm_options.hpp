// DPM's options struct, mapped onto dp::Options; and the struct dpm() returns.
#pragma once

#include <mex.h>

#include <optional>
#include <string>
#include <vector>

#include "dpem/dp/options.hpp"
#include "mx_values.hpp"

namespace dpem::dpm {

struct DpmOptions {
  dp::Options solver;
  bool waitbar = false;
  bool verbose = true;
  bool warnings = true;
  bool save_map = true;
  // One character per input, 'c' continuous or 'd' discrete; empty: all continuous.
  std::string input_type;
  // gN{1}: the cost at the final time, one value per state node (empty when not given).
  std::vector<double> terminal_cost;
  bool has_terminal_cost = false;
  // DPM's Tol is a state difference; dpem's line_tolerance a fraction of the grid's span, so it
  // is converted once the grid is known.
  std::optional<double> line_tolerance_absolute;
  // (x, u) pairs per model call (whole states: at least one state's input combinations); 0
  // calls the model once per stage over all pairs, as DPM does. The default, dpem's block, is
  // faster than that for Octave models too: their temporaries stay in cache
  // (octave/bench/hev_share.m, benchmarks/RESULTS.md, where 32768 pairs were faster still).
  int64_t block_pairs = dp::Options{}.block_pairs;
};

// The options as DPM's dpm() returns them (Waitbar, Verbose, Warnings, SaveMap, MyInf, Minimize,
// BoundaryMethod), DPM's defaults.
MxPtr DefaultOptions();

// Reads DPM's options (absent fields take DPM's defaults); an option that is not supported is an
// error naming it.
DpmOptions ParseOptions(const mxArray* options);

}  // namespace dpem::dpm
