#include "dpm_result.hpp"

#include <map>
#include <string>
#include <vector>

namespace dpem::dpm {

namespace {

// Column k of the trajectory's signals, NaN where the run recorded none.
RowVector SignalRow(const dp::Trajectory& t, std::size_t k) {
  const auto col = static_cast<Eigen::Index>(k);
  if (col < t.signals.cols()) {
    RowVector r(static_cast<octave_idx_type>(t.signals.rows()));
    for (octave_idx_type i = 0; i < r.numel(); ++i) r(i) = t.signals(i, col);
    return r;
  }
  RowVector r(static_cast<octave_idx_type>(t.num_stages()));
  r.fill(octave_NaN);
  return r;
}

template <class Column>
RowVector Row(const Column& c) {
  RowVector r(static_cast<octave_idx_type>(c.size()));
  for (octave_idx_type i = 0; i < r.numel(); ++i) r(i) = c(i);
  return r;
}

RowVector Row(const std::vector<double>& v) {
  RowVector r(static_cast<octave_idx_type>(v.size()));
  for (octave_idx_type i = 0; i < r.numel(); ++i) r(i) = v[static_cast<std::size_t>(i)];
  return r;
}

}  // namespace

octave_scalar_map ResultStruct(const dp::Problem& problem, const dp::Solution& solution,
                               const OctaveModel& model, double solve_seconds) {
  const dp::Trajectory& t = solution.trajectory;
  octave_scalar_map res;
  // The model's signals first, so that DPM's own fields below win where a model names a signal
  // U (as DPM's generated test models do, with the same values).
  std::map<std::string, Cell> cells;
  std::vector<std::string> order;
  const auto& sources = model.signal_sources();
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const RowVector values = SignalRow(t, k);
    if (sources[k].index < 0) {
      res.assign(sources[k].field, values);
      continue;
    }
    Cell& c = cells[sources[k].field];
    if (c.numel() <= sources[k].index) c.resize(dim_vector(1, sources[k].index + 1));
    c(sources[k].index) = values;
  }
  for (const auto& [field, c] : cells) res.assign(field, c);

  Cell x(1, problem.grid.dims()), u(1, problem.inputs.dims());
  for (int i = 0; i < problem.grid.dims(); ++i) x(i) = Row(t.states.col(i));
  for (int j = 0; j < problem.inputs.dims(); ++j) u(j) = Row(t.inputs.col(j));
  res.assign("X", x);
  res.assign("U", u);
  Cell c(1, 1);
  c(0) = Row(t.stage_cost);
  res.assign("C", c);
  res.assign("I", SignalRow(t, sources.size()));

  res.assign("status", dp::ToString(solution.status));
  res.assign("message", solution.message);
  res.assign("cost", solution.cost);
  octave_scalar_map stats;
  const ModelStatistics& m = model.statistics();
  stats.assign("model_seconds", m.seconds);
  stats.assign("convert_seconds", m.convert_seconds);
  stats.assign("model_calls", static_cast<double>(m.calls));
  stats.assign("model_pairs", static_cast<double>(m.pairs));
  stats.assign("backward_seconds", solution.statistics.backward_seconds);
  stats.assign("forward_seconds", solution.statistics.forward_seconds);
  stats.assign("solve_seconds", solve_seconds);
  res.assign("stats", stats);
  return res;
}

octave_scalar_map DynStruct(const dp::Problem& problem, const dp::Solution& solution) {
  octave_scalar_map dyn;
  if (solution.cost_to_go) {
    const dp::CostToGoTables& j = *solution.cost_to_go;
    const int64_t points = j.num_nodes;
    dim_vector dims(static_cast<octave_idx_type>(points), j.num_stages + 1);
    if (points == problem.grid.num_nodes() && problem.grid.dims() > 1) {
      dims.resize(problem.grid.dims() + 1);
      for (int i = 0; i < problem.grid.dims(); ++i) dims(i) = problem.grid.axis(i).size();
      dims(problem.grid.dims()) = j.num_stages + 1;
    }
    NDArray a(dims);
    // A maximizing solve stores -J (options.hpp); DPM's map holds J.
    const double sign = solution.options.maximize ? -1.0 : 1.0;
    for (octave_idx_type i = 0; i < a.numel(); ++i)
      a(i) = sign * j.values[static_cast<std::size_t>(i)];
    Cell jo(1, 1);
    jo(0) = a;
    dyn.assign("Jo", jo);
  }
  if (solution.boundary_lines) {
    const dp::BoundaryLines& b = *solution.boundary_lines;
    octave_scalar_map lo, hi, lines;
    lo.assign("Xo", Row(b.lower));
    lo.assign("Jo", Row(b.lower_cost));
    hi.assign("Xo", Row(b.upper));
    hi.assign("Jo", Row(b.upper_cost));
    lines.assign("lo", lo);
    lines.assign("hi", hi);
    dyn.assign("B", lines);
  }
  return dyn;
}

}  // namespace dpem::dpm
