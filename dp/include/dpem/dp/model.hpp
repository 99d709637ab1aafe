// The model interface: the dynamics x_k+1 = f_k(x_k, u_k, w_k) and the stage cost g_k, evaluated
// over sets of (x, u) pairs at once (the "set implementation").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dpem::dp {

// What a model knows about the stage it is evaluated at.
struct Stage {
  int k = 0;                  // stage index, 0 .. N-1
  double h = 1.0;             // step length (s)
  double time = 0.0;          // t_k = k h
  const double* w = nullptr;  // the exogenous values of stage k (w[0 .. num_exogenous))
  int num_exogenous = 0;
};

// A set of input combinations, one array per input: u[j][i] is input j of combination i.
struct InputSet {
  int64_t size = 0;
  const double* const* u = nullptr;
};

// A set of states, one array per state: x[i][s] is state i of state s.
struct StateSet {
  int64_t size = 0;
  const double* const* x = nullptr;
};

// A set of (x, u) pairs in structure-of-arrays form, and where the model writes its answers.
// Every array holds `size` entries; x[i] and x_next[i] are state i, u[j] is input j.
//
// Layout: the pairs are `num_set_states` groups of `num_set_inputs` consecutive pairs
// (pair p = s * num_set_inputs + i), the state being the same within a group and the inputs
// running through the same combinations in every group. A model may exploit this (state-only
// parts once per group) or ignore it and work element-wise.
struct PairSet {
  int64_t size = 0;
  int64_t num_set_states = 0;
  int64_t num_set_inputs = 0;

  // x[i][p] is state i of pair p. Null only where the model's reads_pair_states() is false and
  // group_states is given (the backward sweep then writes no per-pair states).
  const double* const* x = nullptr;
  const double* const* u = nullptr;
  // group_states[i][g] is state i of group g, the state of all its pairs. The backward sweep
  // gives it; other callers may leave it null (group_state() then reads x).
  const double* const* group_states = nullptr;
  // For each pair, the index of its input in the InputSet given to Model::PrepareStage, and the
  // values PrepareStage computed: value v of input combination i is
  // stage_values[v * stage_values_stride + i].
  // When num_set_inputs == stage_values_stride (the set implementation and the forward
  // simulator), every group runs through all prepared combinations in order: input_index[p] =
  // p % num_set_inputs, so a model may read its stage values contiguously per group.
  const int32_t* input_index = nullptr;
  const double* stage_values = nullptr;
  int64_t stage_values_stride = 0;
  // The values Model::PrepareNodes computed for the groups' states: value v of group g is
  // node_values[v * node_values_stride + g], so that a model reads them without per-pair work.
  // The solver and the simulator always give them when the model's num_node_values() > 0; a
  // PairSet built by hand may leave them null, and a model that wants to serve such callers
  // computes its node values itself then.
  const double* node_values = nullptr;
  int64_t node_values_stride = 0;

  double* const* x_next = nullptr;
  double* cost = nullptr;
  // 1 on entry; the model sets 0 where a limit is exceeded. A non-finite cost or next state makes
  // a pair infeasible as well, so a model may also signal infeasibility with NaN.
  uint8_t* feasible = nullptr;
  // signals[s][p] is signal s of pair p; nullptr when the caller wants no signals (the backward
  // sweep), so a model computes them only when asked.
  double* const* signals = nullptr;

  double stage_value(int v, int64_t p) const {
    return stage_values[v * stage_values_stride + input_index[p]];
  }
  double group_state(int i, int64_t group) const {
    return group_states != nullptr ? group_states[i][group] : x[i][group * num_set_inputs];
  }
  double node_value(int v, int64_t group) const {
    return node_values[v * node_values_stride + group];
  }
};

// A discrete-time model. Evaluate and PrepareNodes are called concurrently from several threads
// and must not modify shared state; PrepareStage is called once per stage and input set, from one
// thread.
class Model {
 public:
  virtual ~Model() = default;

  virtual int num_states() const = 0;
  virtual int num_inputs() const = 0;
  // Names of the signals Evaluate writes when PairSet::signals is not null (engine torque, battery
  // current, ...); the forward simulation records them.
  virtual std::vector<std::string> signal_names() const { return {}; }

  // The split model: how many values per input combination PrepareStage computes. Whatever depends
  // only on (k, u, w) (engine fuel rate, motor losses) is then computed once per stage instead of
  // once per state.
  virtual int num_stage_values() const { return 0; }
  // Writes value v of combination i to stage_values[v * inputs.size + i].
  virtual void PrepareStage(const Stage& /*stage*/, const InputSet& /*inputs*/,
                            double* /*stage_values*/) const {}

  // The same split on the state side: how many values per state PrepareNodes computes.
  // Whatever depends only on (k, x, w) (a battery's open-circuit voltage and resistances at the
  // SOC, a temperature's parameters) is then computed once per stage and state (the backward
  // sweep calls it once per block of states) instead of once per pair, and Evaluate reads it
  // through PairSet::node_value. The results must not depend on how the states are blocked: a
  // state's values are a function of that state alone.
  virtual int num_node_values() const { return 0; }
  // Writes value v of state s to node_values[v * states.size + s].
  virtual void PrepareNodes(const Stage& /*stage*/, const StateSet& /*states*/,
                            double* /*node_values*/) const {}

  virtual void Evaluate(const Stage& stage, const PairSet& pairs) const = 0;

  // Whether Evaluate reads the per-pair states PairSet::x. A model whose state-dependent work is
  // all per group (through PairSet::group_state, its node values) returns false, and the backward
  // sweep then writes no state per pair (8 bytes per pair and state, 5 % of the SOC-table
  // battery's sweep) and passes x = null. Every other caller (the simulator, the scalar
  // reference, the boundary line's search) still gives x.
  virtual bool reads_pair_states() const { return true; }

  // Optional, for the boundary-line method: the dynamics inverted in the state. For every input
  // combination i of `inputs`, writes to x[s][i] (state s) the state from which that input reaches
  // `x_next` (num_states values, the same target for all i), or NaN where none does.
  // `stage_values` are PrepareStage's values for `inputs` (value v of combination i at
  // stage_values[v * inputs.size + i]). Returns false, the default, when the model offers no
  // inverse; the solver then inverts numerically through Evaluate.
  virtual bool InverseState(const Stage& /*stage*/, const InputSet& /*inputs*/,
                            const double* /*stage_values*/, const double* /*x_next*/,
                            double* const* /*x*/) const {
    return false;
  }

  // Optional, for one-state models whose dynamics at a stage are a shift that does not depend on
  // the state (an SOC with constant open-circuit voltage and resistance, say): where, for every
  // state x, Evaluate would give x_next = x + increment[i] (that one floating-point addition),
  // cost[i] and feasible[i] for combination i of `inputs`, the model writes these three arrays
  // and returns true. The backward sweep's fast path (one uniform state) then skips Evaluate at
  // that stage and computes the next states itself, with results bitwise equal to Evaluate's.
  // Called once per stage from one thread, after PrepareStage; `stage_values` as for
  // InverseState. Returns false, the default, where the shift does not hold.
  virtual bool StateIncrement(const Stage& /*stage*/, const InputSet& /*inputs*/,
                              const double* /*stage_values*/, double* /*increment*/,
                              double* /*cost*/, uint8_t* /*feasible*/) const {
    return false;
  }

  // Optional, the same for models with discrete states (Axis::Discrete): where at a stage the
  // continuous states shift by amounts, and the discrete states go to labels, that depend on the
  // input and on the discrete states' present labels only (an SOC with a constant battery beside
  // the engine's on/off flag and the previous gear, say). For the discrete states' labels in
  // `labels` (labels[i] for a discrete state i; the entries of the continuous states are NaN and
  // must not be used), where Evaluate would give, for every value of the continuous states,
  // x_next[i] = x[i] + next[i][c] for a continuous state i (that one floating-point addition),
  // x_next[i] = next[i][c] for a discrete state i, cost[c] and feasible[c] for combination c of
  // `inputs`, the model writes these arrays and returns true. The backward sweep's fast path
  // (one continuous state on a uniform axis beside discrete ones) then skips Evaluate at that
  // stage, with results bitwise equal to Evaluate's. Called once per stage and combination of
  // the discrete states' labels, from one thread, after PrepareStage; `stage_values` as for
  // InverseState. Returns false, the default, where the shift does not hold.
  virtual bool StateShift(const Stage& /*stage*/, const InputSet& /*inputs*/,
                          const double* /*stage_values*/, const double* /*labels*/,
                          double* const* /*next*/, double* /*cost*/, uint8_t* /*feasible*/) const {
    return false;
  }
};

}  // namespace dpem::dp
