#include "dpm_problem.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "dpm_error.hpp"
#include "mx_values.hpp"

namespace dpem::dpm {

namespace {

std::string Entry(const char* what, int i) {
  return std::string(what) + "{" + std::to_string(i + 1) + "}";
}

// A bound of DPM's grd: one value for all stages, or one per stage (`stages` of them).
struct Bound {
  std::vector<double> values;
  bool varies = false;
  double min() const { return *std::min_element(values.begin(), values.end()); }
  double max() const { return *std::max_element(values.begin(), values.end()); }
  double at(int k) const { return varies ? values[static_cast<std::size_t>(k)] : values[0]; }
};

Bound ReadBound(const mxArray* s, const std::string& name, const char* field, int stages) {
  const std::string full = name + "." + field;
  Bound b;
  b.values = Vector(Field(s, name, field), full);
  if (b.values.size() != 1 && b.values.size() != static_cast<std::size_t>(stages)) {
    throw DpmError(full + ": expected 1 value or " + std::to_string(stages) +
                   " (one per stage), got " + std::to_string(b.values.size()));
  }
  b.varies = b.values.size() > 1;
  return b;
}

// Xn{i} or Un{i}: the struct of lo and hi, lo <= hi at every stage.
std::pair<Bound, Bound> ReadLimits(const std::vector<const mxArray*>& c, const char* what, int i,
                                   int stages) {
  const std::string name = Entry(what, i);
  const mxArray* s = Struct(c[static_cast<std::size_t>(i)], name);
  RejectUnknownFields(s, name, {"lo", "hi"});
  Bound lo = ReadBound(s, name, "lo", stages);
  Bound hi = ReadBound(s, name, "hi", stages);
  for (int k = 0; k < stages; ++k) {
    if (lo.at(k) > hi.at(k))
      throw DpmError(name + ": lo > hi (at stage " + std::to_string(k + 1) + ")");
  }
  return {std::move(lo), std::move(hi)};
}

dp::Axis Grid(double lo, double hi, int n, const std::string& name) {
  if (n == 1 && lo != hi) throw DpmError(name + ": one grid point needs lo == hi");
  if (n > 1 && !(lo < hi)) throw DpmError(name + ": two or more grid points need lo < hi");
  return dp::Axis::Uniform(lo, hi, n);
}

}  // namespace

dp::Problem ParseProblem(const mxArray* grd_value, const mxArray* prb_value, DpmOptions& options) {
  const mxArray* prb = Struct(prb_value, "prb");
  RejectUnknownFields(prb, "prb", {"N", "Ts", "W", "N0"});
  const mxArray* grd = Struct(grd_value, "grd");
  RejectUnknownFields(grd, "grd", {"Nx", "Xn", "Nu", "Un", "X0", "XN"});

  dp::Problem p;
  p.num_stages = Count(Field(prb, "prb", "N"), "prb.N");
  const int n = p.num_stages;
  p.h = Scalar(Field(prb, "prb", "Ts"), "prb.Ts");
  if (!(p.h > 0.0)) throw DpmError("prb.Ts: expected a positive time step");
  if (HasField(prb, "N0") && Scalar(GetField(prb, "N0"), "prb.N0") != 1.0) {
    throw DpmError("prb.N0: only N0 = 1 (the forward run from the first stage) is supported");
  }

  // The states: uniform grids between the limits (their extremes where they vary by stage, the
  // per-stage values then being bounds).
  const std::vector<const mxArray*> nx = Cells(Field(grd, "grd", "Nx"), "grd.Nx");
  const int ns = static_cast<int>(nx.size());
  if (ns < 1) throw DpmError("grd.Nx: expected at least one state");
  const std::vector<const mxArray*> xn = Cells(Field(grd, "grd", "Xn"), "grd.Xn", ns);
  const std::vector<const mxArray*> x0 = Cells(Field(grd, "grd", "X0"), "grd.X0", ns);
  std::vector<dp::Axis> axes;
  std::vector<std::string> state_names;
  std::vector<std::pair<Bound, Bound>> state_limits;
  for (int i = 0; i < ns; ++i) {
    const int points = Count(nx[static_cast<std::size_t>(i)], Entry("grd.Nx", i));
    state_limits.push_back(ReadLimits(xn, "grd.Xn", i, n + 1));
    const auto& [lo, hi] = state_limits.back();
    axes.push_back(Grid(lo.min(), hi.max(), points, Entry("grd.Xn", i)));
    state_names.push_back("x" + std::to_string(i + 1));
  }
  p.grid = dp::StateGrid(std::move(axes), std::move(state_names));
  if (std::any_of(state_limits.begin(), state_limits.end(),
                  [](const auto& l) { return l.first.varies || l.second.varies; })) {
    p.state_lower.resize(n + 1, ns);
    p.state_upper.resize(n + 1, ns);
    for (int i = 0; i < ns; ++i) {
      for (int k = 0; k <= n; ++k) {
        p.state_lower(k, i) = state_limits[static_cast<std::size_t>(i)].first.at(k);
        p.state_upper(k, i) = state_limits[static_cast<std::size_t>(i)].second.at(k);
      }
    }
  }
  p.initial_state.resize(ns);
  for (int i = 0; i < ns; ++i) {
    p.initial_state(i) = Scalar(x0[static_cast<std::size_t>(i)], Entry("grd.X0", i));
    const dp::Axis& a = p.grid.axis(i);
    if (p.initial_state(i) < a.lo() || p.initial_state(i) > a.hi()) {
      throw DpmError(Entry("grd.X0", i) + ": " + Number(p.initial_state(i)) +
                     " lies outside the grid " + Entry("grd.Xn", i) + " [" + Number(a.lo()) + ", " +
                     Number(a.hi()) + "]");
    }
  }

  // The final box: grd.XN{i}.lo/hi, each defaulting to the grid's limit.
  p.final_lower.resize(ns);
  p.final_upper.resize(ns);
  for (int i = 0; i < ns; ++i) {
    p.final_lower(i) = p.grid.axis(i).lo();
    p.final_upper(i) = p.grid.axis(i).hi();
  }
  if (HasField(grd, "XN")) {
    const std::vector<const mxArray*> xf = Cells(GetField(grd, "XN"), "grd.XN", ns);
    for (int i = 0; i < ns; ++i) {
      const std::string name = Entry("grd.XN", i);
      const mxArray* s = Struct(xf[static_cast<std::size_t>(i)], name);
      RejectUnknownFields(s, name, {"lo", "hi"});
      if (HasField(s, "lo")) p.final_lower(i) = Scalar(GetField(s, "lo"), name + ".lo");
      if (HasField(s, "hi")) p.final_upper(i) = Scalar(GetField(s, "hi"), name + ".hi");
      if (p.final_lower(i) > p.final_upper(i)) throw DpmError(name + ": lo > hi");
      // A box reaching beyond the grid means the grid's edge there (no state leaves the grid).
      const dp::Axis& a = p.grid.axis(i);
      if (p.final_lower(i) > a.hi() || p.final_upper(i) < a.lo()) {
        throw DpmError(name + ": [" + Number(p.final_lower(i)) + ", " + Number(p.final_upper(i)) +
                       "] lies outside the grid " + Entry("grd.Xn", i) + " [" + Number(a.lo()) +
                       ", " + Number(a.hi()) + "]");
      }
      p.final_lower(i) = std::max(p.final_lower(i), a.lo());
      p.final_upper(i) = std::min(p.final_upper(i), a.hi());
    }
  }

  // The inputs: uniform grids, continuous or (InputType 'd') discrete.
  const std::vector<const mxArray*> nu = Cells(Field(grd, "grd", "Nu"), "grd.Nu");
  const int ni = static_cast<int>(nu.size());
  if (ni < 1) throw DpmError("grd.Nu: expected at least one input");
  const std::vector<const mxArray*> un = Cells(Field(grd, "grd", "Un"), "grd.Un", ni);
  if (!options.input_type.empty() && options.input_type.size() != static_cast<std::size_t>(ni)) {
    throw DpmError("options.InputType: expected one character per input (" + std::to_string(ni) +
                   "), got '" + options.input_type + "'");
  }
  std::vector<dp::Input> inputs;
  std::vector<std::pair<Bound, Bound>> input_limits;
  for (int j = 0; j < ni; ++j) {
    const int points = Count(nu[static_cast<std::size_t>(j)], Entry("grd.Nu", j));
    input_limits.push_back(ReadLimits(un, "grd.Un", j, n));
    const auto& [lo, hi] = input_limits.back();
    dp::Axis axis = Grid(lo.min(), hi.max(), points, Entry("grd.Un", j));
    const char type =
        options.input_type.empty() ? 'c' : options.input_type[static_cast<std::size_t>(j)];
    const std::string input_name = "u" + std::to_string(j + 1);
    if (type == 'c') {
      inputs.push_back(dp::Input::Continuous(input_name, std::move(axis)));
    } else if (type == 'd') {
      const auto v = axis.points();
      inputs.push_back(dp::Input::Discrete(input_name, std::vector<double>(v.begin(), v.end())));
    } else {
      throw DpmError(std::string("options.InputType: expected 'c' or 'd' for each input, got '") +
                     type + "'");
    }
  }
  p.inputs = dp::InputGrid(std::move(inputs));
  if (std::any_of(input_limits.begin(), input_limits.end(),
                  [](const auto& l) { return l.first.varies || l.second.varies; })) {
    p.input_lower.resize(n, ni);
    p.input_upper.resize(n, ni);
    for (int j = 0; j < ni; ++j) {
      for (int k = 0; k < n; ++k) {
        p.input_lower(k, j) = input_limits[static_cast<std::size_t>(j)].first.at(k);
        p.input_upper(k, j) = input_limits[static_cast<std::size_t>(j)].second.at(k);
      }
    }
  }

  // The exogenous signals: prb.W{i}(k) is the value of stage k (1 .. N).
  if (HasField(prb, "W")) {
    const std::vector<const mxArray*> w = Cells(GetField(prb, "W"), "prb.W");
    p.exogenous = dp::ExogenousTable(n, static_cast<int>(w.size()));
    for (int i = 0; i < static_cast<int>(w.size()); ++i) {
      const std::string name = Entry("prb.W", i);
      const std::vector<double> v = Vector(w[static_cast<std::size_t>(i)], name);
      if (v.size() < static_cast<std::size_t>(n)) {
        throw DpmError(name + ": expected prb.N = " + std::to_string(n) + " values, got " +
                       std::to_string(v.size()));
      }
      for (int k = 0; k < n; ++k) p.exogenous(k, i) = v[static_cast<std::size_t>(k)];
      p.exogenous_names.push_back("w" + std::to_string(i + 1));
    }
  }

  // What of the options needs the grid.
  if (options.has_terminal_cost) {
    if (static_cast<int64_t>(options.terminal_cost.size()) != p.grid.num_nodes()) {
      throw DpmError("options.gN{1}: expected one value per state node (" +
                     std::to_string(p.grid.num_nodes()) + "), got " +
                     std::to_string(options.terminal_cost.size()));
    }
    // Octave's and MATLAB's column-major order is the grid's node order (the first state fastest).
    p.terminal_cost_table = Eigen::Map<const Eigen::VectorXd>(
        options.terminal_cost.data(), static_cast<Eigen::Index>(options.terminal_cost.size()));
  }
  if (options.line_tolerance_absolute) {
    const double span = p.grid.axis(0).hi() - p.grid.axis(0).lo();
    options.solver.line_tolerance = span > 0.0 ? *options.line_tolerance_absolute / span : 1e-10;
  }
  // BlockPairs pairs per model call, or (0) one call per stage over all its pairs, the boundary
  // line's two extra nodes included.
  options.solver.block_pairs = options.block_pairs > 0
                                   ? options.block_pairs
                                   : (p.grid.num_nodes() + 2) * p.inputs.num_combinations();
  return p;
}

}  // namespace dpem::dpm
