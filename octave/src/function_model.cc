#include "function_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "dpm_error.hpp"
#include "mex_host.hpp"

namespace dpem::dpm {

namespace {

// The pairs as an array of `rows` x n / rows: one column per state of the set when the pairs are
// its groups (the inputs running down each column), so that a model can compute what depends on
// the inputs only once, on the first column, and let Octave or MATLAB broadcast it.
MxPtr Pairs(const double* data, int64_t n, int64_t rows) {
  MxPtr m = DoubleMatrix(rows, n / rows);
  std::copy_n(data, n, static_cast<double*>(mxGetData(m.get())));
  return m;
}

// One output array of the model: real, with one value per pair or one for all. `what` names it
// and `where` the stage, both called only for a message, so that a good call builds no strings.
template <class What, class Where>
const mxArray* OutputArray(const mxArray* v, int64_t n, const What& what, const Where& where) {
  if (v != nullptr && mxIsComplex(v)) {
    throw DpmError(where() + ": the model returned " + what() +
                   " complex (a sqrt or log of a negative number?); mark such pairs in I instead");
  }
  if (!IsRealArray(v)) {
    throw DpmError(where() + ": the model returned " + what() + " as a " + ClassName(v) +
                   ", expected a real array");
  }
  const auto numel = static_cast<int64_t>(mxGetNumberOfElements(v));
  if (numel != n && numel != 1) {
    throw DpmError(where() + ": the model returned " + what() + " with " + std::to_string(numel) +
                   " elements, expected " + std::to_string(n) + " (one per (x, u) pair) or 1");
  }
  return v;
}

std::string Braced(const std::string& name, int index) {
  return index < 0 ? name : name + "{" + std::to_string(index + 1) + "}";
}

// Entry `index` of the cell `c`, null where there is none.
const mxArray* Entry(const mxArray* c, int64_t index) {
  if (c == nullptr || !mxIsCell(c) || static_cast<int64_t>(mxGetNumberOfElements(c)) <= index) {
    return nullptr;
  }
  return mxGetCell(c, static_cast<mwIndex>(index));
}

}  // namespace

FunctionModel::FunctionModel(const mxArray* function, const mxArray* parameters, int num_states,
                             int num_inputs, int num_stages)
    : function_(const_cast<mxArray*>(function)),
      parameters_(const_cast<mxArray*>(parameters)),
      num_states_(num_states),
      num_inputs_(num_inputs),
      num_stages_(num_stages) {}

std::string FunctionModel::Where(const dp::Stage& stage) const {
  return "stage " + std::to_string(stage.k + 1) + " (of " + std::to_string(num_stages_) + ")";
}

FunctionModel::Outputs FunctionModel::Call(const dp::Stage& stage, int64_t n, int64_t rows,
                                           const double* const* x, const double* const* u,
                                           int outputs) const {
  // Ctrl-C where the host lets a MEX function see it (MATLAB), before the next call.
  if (InterruptPending()) throw DpmError("interrupted (Ctrl-C)");
  const auto copy_start = std::chrono::steady_clock::now();
  std::vector<MxPtr> xs, us, ws;
  for (int i = 0; i < num_states_; ++i) xs.push_back(Pairs(x[i], n, rows));
  for (int j = 0; j < num_inputs_; ++j) us.push_back(Pairs(u[j], n, rows));
  for (int i = 0; i < stage.num_exogenous; ++i) ws.push_back(Double(stage.w[i]));
  StructBuilder inp;
  inp.Set("X", CellRow(std::move(xs)));
  inp.Set("U", CellRow(std::move(us)));
  inp.Set("W", CellRow(std::move(ws)));
  inp.Set("Ts", Double(stage.h));
  const MxPtr inp_value = inp.Release();
  mxArray* args[3] = {function_, inp_value.get(), parameters_};
  mxArray* raw[4] = {nullptr, nullptr, nullptr, nullptr};
  const auto start = std::chrono::steady_clock::now();
  statistics_.convert_seconds += std::chrono::duration<double>(start - copy_start).count();
  const std::optional<std::string> failure = CallFunction(outputs, raw, 3, args);
  // Owned from here, whichever way this returns.
  Outputs out;
  for (int k = 0; k < 4; ++k) out[static_cast<std::size_t>(k)].reset(raw[k]);
  if (failure) throw DpmError(Where(stage) + ": the model failed: " + *failure);
  statistics_.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  statistics_.calls += 1;
  statistics_.pairs += n;
  int returned = 0;
  while (returned < outputs && out[static_cast<std::size_t>(returned)]) ++returned;
  if (returned < std::min(outputs, 2)) {
    throw DpmError(Where(stage) + ": the model returned " + std::to_string(returned) +
                   " outputs, expected [X, C, I, out]");
  }
  return out;
}

void FunctionModel::Probe(const dp::Problem& problem) {
  // How many outputs the function declares (-1: varargout), to ask for no more. Builtins and some
  // handles have no declared count (nargout fails on them): then all four are asked for.
  int declared = -1;
  {
    MxPtr name = String("nargout");
    mxArray* args[2] = {name.get(), function_};
    mxArray* raw[1] = {nullptr};
    if (!CallFunction(1, raw, 2, args)) {
      const MxPtr count(raw[0]);
      if (count && IsRealArray(count.get()) && mxGetNumberOfElements(count.get()) == 1) {
        declared = static_cast<int>(mxGetScalar(count.get()));
      }
    }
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
  Outputs out;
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
  const mxArray* s = out[3].get();
  if (outputs_ < 4 || s == nullptr || mxIsEmpty(s)) return;
  const std::string where = Where(stage) + ", the first call";
  if (!mxIsStruct(s) || mxGetNumberOfElements(s) != 1) {
    throw DpmError(where + ": the model's fourth output (the signals) is a " + ClassName(s) +
                   ", expected a scalar struct");
  }
  for (const std::string& name : FieldNames(s)) {
    // X, C and I are the result's own fields (DPM's out.X, out.C, out.I).
    if (name == "X" || name == "C" || name == "I") continue;
    const mxArray* v = GetField(s, name.c_str());
    if (v != nullptr && mxIsCell(v)) {
      const auto entries = static_cast<int>(mxGetNumberOfElements(v));
      for (int i = 0; i < entries; ++i) signals_.push_back({name, i});
    } else if (IsRealArray(v)) {
      signals_.push_back({name, -1});
    } else {
      throw DpmError(where + ": the model's signal out." + name + " is a " + ClassName(v) +
                     ", expected a real array or a cell of them");
    }
  }
}

std::vector<std::string> FunctionModel::signal_names() const {
  std::vector<std::string> names;
  for (const SignalSource& s : signals_) {
    names.push_back(Braced(s.field, s.index));
  }
  names.push_back("I");
  return names;
}

void FunctionModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const int64_t n = pairs.size;
  const bool signals = pairs.signals != nullptr;
  // The backward sweep needs no signals, so the fourth output is not asked for there.
  const int outputs = signals ? outputs_ : std::min(outputs_, 3);
  const bool groups = pairs.num_set_inputs > 0 && pairs.num_set_inputs * pairs.num_set_states == n;
  const Outputs out = Call(stage, n, groups ? pairs.num_set_inputs : n, pairs.x, pairs.u, outputs);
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

  const mxArray* xs = out[0].get();
  if (!mxIsCell(xs) || static_cast<int>(mxGetNumberOfElements(xs)) != num_states_) {
    throw DpmError(where() + ": the model returned X as a " + ClassName(xs) + " with " +
                   std::to_string(mxGetNumberOfElements(xs)) + " entries, expected a cell of " +
                   std::to_string(num_states_) + " (one per state)");
  }
  for (int i = 0; i < num_states_; ++i) {
    const auto what = [i] { return Braced("X", i); };
    CopyDoubles(OutputArray(Entry(xs, i), n, what, where), pairs.x_next[i], n);
  }
  const mxArray* cs = out[1].get();
  if (!mxIsCell(cs) || mxGetNumberOfElements(cs) < 1) {
    throw DpmError(where() + ": the model returned C as a " + ClassName(cs) +
                   ", expected a cell {cost}");
  }
  CopyDoubles(OutputArray(
                  Entry(cs, 0), n, [] { return std::string("C{1}"); }, where),
              pairs.cost, n);
  const int mask = static_cast<int>(signals_.size());  // the signal "I"
  if (outputs >= 3 && out[2]) {
    const mxArray* infeasible = OutputArray(
        out[2].get(), n, [] { return std::string("I"); }, where);
    mask_.resize(static_cast<std::size_t>(n));
    CopyDoubles(infeasible, mask_.data(), n);
    for (int64_t p = 0; p < n; ++p) {
      const double v = mask_[static_cast<std::size_t>(p)];
      if (v != 0.0) pairs.feasible[p] = 0;
      if (signals) pairs.signals[mask][p] = v != 0.0 ? 1.0 : 0.0;
    }
  } else if (signals) {
    std::fill_n(pairs.signals[mask], n, 0.0);
  }
  if (!signals) return;
  if (signals_.empty()) return;
  const mxArray* s = out[3].get();
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1) {
    throw DpmError(where() +
                   ": the model's fourth output (the signals) is missing or not a struct");
  }
  for (std::size_t k = 0; k < signals_.size(); ++k) {
    const SignalSource& src = signals_[k];
    const auto name = [&] { return "out." + Braced(src.field, src.index); };
    if (!HasField(s, src.field.c_str())) {
      throw DpmError(where() + ": the model returned no signal " + name());
    }
    const mxArray* v = GetField(s, src.field.c_str());
    if (src.index >= 0) {
      v = Entry(v, src.index);
      if (v == nullptr) throw DpmError(where() + ": the model's signal " + name() + " is missing");
    }
    CopyDoubles(OutputArray(v, n, name, where), pairs.signals[k], n);
  }
}

}  // namespace dpem::dpm
