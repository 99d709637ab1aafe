#include "dpm_result.hpp"

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace dpem::dpm {

namespace {

// Column k of the trajectory's signals, NaN where the run recorded none.
MxPtr SignalRow(const dp::Trajectory& t, std::size_t k) {
  const auto col = static_cast<Eigen::Index>(k);
  if (col < t.signals.cols()) {
    std::vector<double> r(static_cast<std::size_t>(t.signals.rows()));
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = t.signals(static_cast<Eigen::Index>(i), col);
    return Row(r.data(), static_cast<int64_t>(r.size()));
  }
  const std::vector<double> r(static_cast<std::size_t>(t.num_stages()),
                              std::numeric_limits<double>::quiet_NaN());
  return Row(r.data(), static_cast<int64_t>(r.size()));
}

template <class Column>
MxPtr ColumnRow(const Column& c) {
  std::vector<double> r(static_cast<std::size_t>(c.size()));
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = c(static_cast<Eigen::Index>(i));
  return Row(r.data(), static_cast<int64_t>(r.size()));
}

MxPtr VectorRow(const std::vector<double>& v) {
  return Row(v.data(), static_cast<int64_t>(v.size()));
}

}  // namespace

MxPtr ResultStruct(const dp::Problem& problem, const dp::Solution& solution,
                   const FunctionModel& model, double solve_seconds) {
  const dp::Trajectory& t = solution.trajectory;
  StructBuilder res;
  // The model's signals first, so that DPM's own fields below win where a model names a signal
  // U (as DPM's generated test models do, with the same values).
  std::map<std::string, std::vector<MxPtr>> cells;
  const auto& sources = model.signal_sources();
  for (std::size_t k = 0; k < sources.size(); ++k) {
    MxPtr values = SignalRow(t, k);
    if (sources[k].index < 0) {
      res.Set(sources[k].field, std::move(values));
      continue;
    }
    // The entries of a cell signal come in order (FunctionModel::Probe), so index = size.
    std::vector<MxPtr>& c = cells[sources[k].field];
    c.resize(std::max(c.size(), static_cast<std::size_t>(sources[k].index + 1)));
    c[static_cast<std::size_t>(sources[k].index)] = std::move(values);
  }
  for (auto& [field, c] : cells) res.Set(field, CellRow(std::move(c)));

  std::vector<MxPtr> x, u, c;
  for (int i = 0; i < problem.grid.dims(); ++i) x.push_back(ColumnRow(t.states.col(i)));
  for (int j = 0; j < problem.inputs.dims(); ++j) u.push_back(ColumnRow(t.inputs.col(j)));
  c.push_back(ColumnRow(t.stage_cost));
  res.Set("X", CellRow(std::move(x)));
  res.Set("U", CellRow(std::move(u)));
  res.Set("C", CellRow(std::move(c)));
  res.Set("I", SignalRow(t, sources.size()));

  res.Set("status", String(dp::ToString(solution.status)));
  res.Set("message", String(solution.message));
  res.Set("cost", Double(solution.cost));
  StructBuilder stats;
  const ModelStatistics& m = model.statistics();
  stats.Set("model_seconds", Double(m.seconds));
  stats.Set("convert_seconds", Double(m.convert_seconds));
  stats.Set("model_calls", Double(static_cast<double>(m.calls)));
  stats.Set("model_pairs", Double(static_cast<double>(m.pairs)));
  stats.Set("backward_seconds", Double(solution.statistics.backward_seconds));
  stats.Set("forward_seconds", Double(solution.statistics.forward_seconds));
  stats.Set("solve_seconds", Double(solve_seconds));
  res.Set("stats", stats.Release());
  return res.Release();
}

MxPtr DynStruct(const dp::Problem& problem, const dp::Solution& solution) {
  StructBuilder dyn;
  if (solution.cost_to_go) {
    const dp::CostToGoTables& j = *solution.cost_to_go;
    std::vector<mwSize> dims = {static_cast<mwSize>(j.num_nodes),
                                static_cast<mwSize>(j.num_stages + 1)};
    if (j.num_nodes == problem.grid.num_nodes() && problem.grid.dims() > 1) {
      dims.clear();
      for (int i = 0; i < problem.grid.dims(); ++i) {
        dims.push_back(static_cast<mwSize>(problem.grid.axis(i).size()));
      }
      dims.push_back(static_cast<mwSize>(j.num_stages + 1));
    }
    MxPtr a(mxCreateNumericArray(static_cast<mwSize>(dims.size()), dims.data(), mxDOUBLE_CLASS,
                                 mxREAL));
    if (!a) throw std::bad_alloc();
    // A maximizing solve stores -J (options.hpp); DPM's map holds J.
    const double sign = solution.options.maximize ? -1.0 : 1.0;
    double* values = static_cast<double*>(mxGetData(a.get()));
    const std::size_t count = mxGetNumberOfElements(a.get());
    for (std::size_t i = 0; i < count; ++i) values[i] = sign * j.values[i];
    std::vector<MxPtr> jo;
    jo.push_back(std::move(a));
    dyn.Set("Jo", CellRow(std::move(jo)));
  }
  if (solution.boundary_lines) {
    const dp::BoundaryLines& b = *solution.boundary_lines;
    StructBuilder lo, hi, lines;
    lo.Set("Xo", VectorRow(b.lower));
    lo.Set("Jo", VectorRow(b.lower_cost));
    hi.Set("Xo", VectorRow(b.upper));
    hi.Set("Jo", VectorRow(b.upper_cost));
    lines.Set("lo", lo.Release());
    lines.Set("hi", hi.Release());
    dyn.Set("B", lines.Release());
  }
  return dyn.Release();
}

}  // namespace dpem::dpm
