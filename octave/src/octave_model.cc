#include "octave_model.hpp"

#include <octave/interpreter.h>
#include <octave/ov-struct.h>
#include <octave/parse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "dpm_error.hpp"

namespace dpem::dpm {

namespace {

// The pairs as an array of `rows` x n / rows: one column per state of the set when the pairs are
// its groups (the inputs running down each column), so that a model can compute what depends on
// the inputs only once, on the first column, and let Octave broadcast it.
Matrix Pairs(const double* data, int64_t n, int64_t rows) {
  Matrix m(static_cast<octave_idx_type>(rows), static_cast<octave_idx_type>(n / rows));
  std::copy_n(data, n, m.fortran_vec());
  return m;
}

// One output array of the model: real, with one value per pair or one for all. `what` names it
// and `where` the stage, both called only for a message, so that a good call builds no strings.
template <class What, class Where>
NDArray OutputArray(const octave_value& v, int64_t n, const What& what, const Where& where) {
  if (!(v.isnumeric() || v.islogical())) {
    throw DpmError(where() + ": the model returned " + what() + " as a " + v.class_name() +
                   ", expected a real array");
  }
  if (v.iscomplex()) {
    throw DpmError(where() + ": the model returned " + what() +
                   " complex (a sqrt or log of a negative number?); mark such pairs in I instead");
  }
  if (v.numel() != n && v.numel() != 1) {
    throw DpmError(where() + ": the model returned " + what() + " with " +
                   std::to_string(v.numel()) + " elements, expected " + std::to_string(n) +
                   " (one per (x, u) pair) or 1");
  }
  return v.array_value();
}

std::string Braced(const std::string& name, int index) {
  return index < 0 ? name : name + "{" + std::to_string(index + 1) + "}";
}

void Store(const NDArray& a, int64_t n, double* out) {
  if (a.numel() == 1) {
    std::fill_n(out, n, a(0));
  } else {
    std::copy_n(a.data(), n, out);
  }
}

}  // namespace

OctaveModel::OctaveModel(octave_value function, octave_value parameters, int num_states,
                         int num_inputs, int num_stages)
    : function_(std::move(function)),
      parameters_(std::move(parameters)),
      num_states_(num_states),
      num_inputs_(num_inputs),
      num_stages_(num_stages) {}

std::string OctaveModel::Where(const dp::Stage& stage) const {
  return "stage " + std::to_string(stage.k + 1) + " (of " + std::to_string(num_stages_) + ")";
}

octave_value_list OctaveModel::Call(const dp::Stage& stage, int64_t n, int64_t rows,
                                    const double* const* x, const double* const* u,
                                    int outputs) const {
  const auto copy_start = std::chrono::steady_clock::now();
  Cell xs(1, num_states_), us(1, num_inputs_), ws(1, stage.num_exogenous);
  for (int i = 0; i < num_states_; ++i) xs(i) = Pairs(x[i], n, rows);
  for (int j = 0; j < num_inputs_; ++j) us(j) = Pairs(u[j], n, rows);
  for (int i = 0; i < stage.num_exogenous; ++i) ws(i) = stage.w[i];
  octave_scalar_map inp;
  inp.assign("X", xs);
  inp.assign("U", us);
  inp.assign("W", ws);
  inp.assign("Ts", stage.h);
  octave_value_list args;
  args(0) = inp;
  args(1) = parameters_;
  const auto start = std::chrono::steady_clock::now();
  statistics_.convert_seconds += std::chrono::duration<double>(start - copy_start).count();
  octave_value_list out;
  try {
    out = octave::feval(function_, args, outputs);
  } catch (const octave::execution_exception& e) {
    // The interpreter is left ready for the next command; the error is raised again at the
    // oct-file's boundary, once the solver has unwound.
    if (octave::interpreter* interp = octave::interpreter::the_interpreter()) {
      interp->recover_from_exception();
    }
    throw DpmError(Where(stage) + ": the model failed: " + e.message());
  }
  statistics_.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  statistics_.calls += 1;
  statistics_.pairs += n;
  if (out.length() < std::min(outputs, 2)) {
    throw DpmError(Where(stage) + ": the model returned " + std::to_string(out.length()) +
                   " outputs, expected [X, C, I, out]");
  }
  return out;
}

void OctaveModel::Probe(const dp::Problem& problem) {
  // How many outputs the function declares (-1: varargout), to ask for no more.
  int declared = -1;
  try {
    const octave_value_list n = octave::feval("nargout", octave_value_list(function_), 1);
    if (n.length() > 0) declared = n(0).int_value();
  } catch (const octave::execution_exception&) {
    if (octave::interpreter* interp = octave::interpreter::the_interpreter()) {
      interp->recover_from_exception();
    }
    // Builtins and some handles have no declared count; ask for all four.
  }
  outputs_ = declared < 0 ? 4 : std::min(declared, 4);
  if (outputs_ < 2) {
    throw DpmError("model: declares " + std::to_string(declared) +
                   " outputs, expected at least [X, C] (DPM's [X, C, I, out])");
  }
  const dp::Stage stage = problem.StageAt(0);
  std::vector<double> x(problem.initial_state.data(),
                        problem.initial_state.data() + problem.initial_state.size());
  std::vector<double> u(static_cast<std::size_t>(num_inputs_));
  for (int j = 0; j < num_inputs_; ++j)
    u[static_cast<std::size_t>(j)] = problem.inputs.input(j).values.lo();
  std::vector<const double*> xp, up;
  for (double& v : x) xp.push_back(&v);
  for (double& v : u) up.push_back(&v);
  octave_value_list out;
  if (declared >= 0) {
    out = Call(stage, 1, 1, xp.data(), up.data(), outputs_);
  } else {
    // An anonymous function or varargout declares no count: ask for four outputs, and for fewer
    // where that fails (an anonymous deal(X, C, I)); the first failure is the one reported.
    std::optional<DpmError> first;
    for (outputs_ = 4; outputs_ >= 2; --outputs_) {
      try {
        out = Call(stage, 1, 1, xp.data(), up.data(), outputs_);
        break;
      } catch (const DpmError& e) {
        if (!first) first = e;
      }
    }
    if (outputs_ < 2) throw *first;
  }
  signals_.clear();
  if (outputs_ < 4 || out.length() < 4 || out(3).isempty()) return;
  const std::string where = Where(stage) + ", the first call";
  if (!out(3).isstruct() || out(3).numel() != 1) {
    throw DpmError(where + ": the model's fourth output (the signals) is a " + out(3).class_name() +
                   ", expected a scalar struct");
  }
  const octave_scalar_map s = out(3).scalar_map_value();
  const string_vector fields = s.fieldnames();
  for (octave_idx_type f = 0; f < fields.numel(); ++f) {
    const std::string name = fields(f);
    // X, C and I are the result's own fields (DPM's out.X, out.C, out.I).
    if (name == "X" || name == "C" || name == "I") continue;
    const octave_value v = s.getfield(name);
    if (v.iscell()) {
      const Cell c = v.cell_value();
      for (octave_idx_type i = 0; i < c.numel(); ++i)
        signals_.push_back({name, static_cast<int>(i)});
    } else if (v.isnumeric() || v.islogical()) {
      signals_.push_back({name, -1});
    } else {
      throw DpmError(where + ": the model's signal out." + name + " is a " + v.class_name() +
                     ", expected a real array or a cell of them");
    }
  }
}

std::vector<std::string> OctaveModel::signal_names() const {
  std::vector<std::string> names;
  for (const SignalSource& s : signals_) {
    names.push_back(Braced(s.field, s.index));
  }
  names.push_back("I");
  return names;
}

void OctaveModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const int64_t n = pairs.size;
  const bool signals = pairs.signals != nullptr;
  // The backward sweep needs no signals, so the fourth output is not asked for there.
  const int outputs = signals ? outputs_ : std::min(outputs_, 3);
  const bool groups = pairs.num_set_inputs > 0 && pairs.num_set_inputs * pairs.num_set_states == n;
  const octave_value_list out =
      Call(stage, n, groups ? pairs.num_set_inputs : n, pairs.x, pairs.u, outputs);
  // The copy of the outputs, whichever way Evaluate returns.
  struct CopyTimer {
    ModelStatistics& statistics;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    ~CopyTimer() {
      statistics.convert_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } copy_timer{statistics_};
  const auto where = [&] { return Where(stage); };

  if (!out(0).iscell() || out(0).numel() != num_states_) {
    throw DpmError(where() + ": the model returned X as a " + out(0).class_name() + " with " +
                   std::to_string(out(0).numel()) + " entries, expected a cell of " +
                   std::to_string(num_states_) + " (one per state)");
  }
  const Cell xs = out(0).cell_value();
  for (int i = 0; i < num_states_; ++i) {
    const auto what = [i] { return Braced("X", i); };
    Store(OutputArray(xs(i), n, what, where), n, pairs.x_next[i]);
  }
  if (!out(1).iscell() || out(1).numel() < 1) {
    throw DpmError(where() + ": the model returned C as a " + out(1).class_name() +
                   ", expected a cell {cost}");
  }
  Store(OutputArray(
            out(1).cell_value()(0), n, [] { return std::string("C{1}"); }, where),
        n, pairs.cost);
  const int mask = static_cast<int>(signals_.size());  // the signal "I"
  if (outputs >= 3 && out.length() >= 3) {
    const NDArray infeasible = OutputArray(
        out(2), n, [] { return std::string("I"); }, where);
    const bool one = infeasible.numel() == 1;
    for (int64_t p = 0; p < n; ++p) {
      const double v = infeasible(one ? 0 : static_cast<octave_idx_type>(p));
      if (v != 0.0) pairs.feasible[p] = 0;
      if (signals) pairs.signals[mask][p] = v != 0.0 ? 1.0 : 0.0;
    }
  } else if (signals) {
    std::fill_n(pairs.signals[mask], n, 0.0);
  }
  if (!signals) return;
  if (signals_.empty()) return;
  if (out.length() < 4 || !out(3).isstruct() || out(3).numel() != 1) {
    throw DpmError(where() +
                   ": the model's fourth output (the signals) is missing or not a struct");
  }
  const octave_scalar_map s = out(3).scalar_map_value();
  for (std::size_t k = 0; k < signals_.size(); ++k) {
    const SignalSource& src = signals_[k];
    const auto name = [&] { return "out." + Braced(src.field, src.index); };
    if (!s.isfield(src.field)) throw DpmError(where() + ": the model returned no signal " + name());
    octave_value v = s.getfield(src.field);
    if (src.index >= 0) {
      if (!v.iscell() || v.numel() <= src.index) {
        throw DpmError(where() + ": the model's signal " + name() + " is missing");
      }
      v = v.cell_value()(src.index);
    }
    Store(OutputArray(v, n, name, where), n, pairs.signals[k]);
  }
}

}  // namespace dpem::dpm
