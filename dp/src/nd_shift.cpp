#include "detail/nd_shift.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "detail/finite_values.hpp"
#include "detail/pair_rules.hpp"

namespace dpem::dp::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Whether the path suits the problem: one continuous state on a uniform axis, the others
// discrete, no boundary line (whose cells need the general interpolation). One state alone takes
// the path with the level set only: without it, the 1-state kernel (uniform_kernel.hpp) serves.
bool Suits(const Problem& problem, const Options& options, int* continuous) {
  const StateGrid& grid = problem.grid;
  if (!options.fast_paths || options.boundary == Boundary::kLine) return false;
  if (grid.dims() < 1 || (grid.dims() == 1 && options.boundary != Boundary::kLevelSet)) {
    return false;
  }
  if (grid.num_nodes() >= std::numeric_limits<int32_t>::max() / 2) return false;
  int found = -1;
  for (int i = 0; i < grid.dims(); ++i) {
    if (grid.axis(i).is_discrete()) continue;
    if (found >= 0) return false;
    found = i;
  }
  if (found < 0) return false;
  const Axis& axis = grid.axis(found);
  if (!axis.is_uniform() || axis.size() < 2) return false;
  // The level set's kernel locates next states clamped to the axis without testing that they
  // lie on it: its last node must.
  if (options.boundary == Boundary::kLevelSet && !((axis.hi() - axis.lo()) * axis.inverse_step() <=
                                                   (axis.size() - 1) + Axis::kEdgeTolerance)) {
    return false;
  }
  *continuous = found;
  return true;
}

int64_t Padded(int64_t n) { return (n + 3) / 4 * 4; }

// DiscreteIndex(axis, y), first by an exact match against a few labels: a label is its own node
// (Axis::Locate lands on it within kEdgeTolerance, whatever the rounding of its arithmetic), and
// the model's next labels are labels but for the odd pair, which the search takes as before. The
// search cost most of the preparation of a stage.
int NodeOfLabel(const Axis& axis, double y) {
  if (axis.size() <= 16) {
    for (int n = 0; n < axis.size(); ++n) {
      if (axis[n] == y) return n;
    }
  }
  return DiscreteIndex(axis, y);
}

int64_t Combinations(const StateGrid& grid) {
  int64_t n = 1;
  for (int i = 0; i < grid.dims(); ++i) n *= grid.axis(i).is_discrete() ? grid.axis(i).size() : 1;
  return n;
}

}  // namespace

int64_t NdShift::Bytes(const Problem& problem, const Options& options) {
  int continuous;
  if (!Suits(problem, options, &continuous)) return 0;
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t nu = problem.inputs.num_combinations();
  const int64_t per_input = Combinations(problem.grid) * Padded(nu) * (4 * 8 + 4);
  const int64_t cells = nodes * (options.boundary == Boundary::kLevelSet ? 4 : 2) * 8;
  const int64_t answers = Combinations(problem.grid) * nu * (problem.grid.dims() * 8 + 9);
  return per_input + cells + nodes * (4 + 8 * problem.grid.dims()) + answers;
}

NdShift::NdShift(const Problem& problem, const Options& options) : problem_(problem) {
  eligible_ = Suits(problem, options, &continuous_);
  if (!eligible_) return;
  const StateGrid& grid = problem.grid;
  level_set_ = options.boundary == Boundary::kLevelSet;
  nearest_ = options.interpolation == Interpolation::kNearest;
  for (int i = 0; i < grid.dims(); ++i) {
    if (!grid.axis(i).is_discrete()) continue;
    discrete_.push_back(i);
    discrete_scale_.push_back(OffGridScale(grid.axis(i)));
  }
  discrete_lower_.resize(discrete_.size());
  discrete_upper_.resize(discrete_.size());
  combinations_ = Combinations(grid);
  nu_ = problem.inputs.num_combinations();
  padded_ = Padded(nu_);
  const int64_t nodes = grid.num_nodes();
  combination_of_node_.resize(static_cast<std::size_t>(nodes));
  node_values_.resize(static_cast<std::size_t>(nodes * grid.dims()));
  for (int64_t n = 0; n < nodes; ++n) grid.NodeValues(n, node_values_.data() + n * grid.dims());
  for (int64_t n = 0; n < nodes; ++n) {
    int64_t d = 0, weight = 1;
    for (int i : discrete_) {
      d += grid.Index(n, i) * weight;
      weight *= grid.axis(i).size();
    }
    combination_of_node_[static_cast<std::size_t>(n)] = static_cast<int32_t>(d);
  }
  // Sized once per solve; the padding stays unusable.
  const auto entries = static_cast<std::size_t>(combinations_ * padded_);
  increment_.assign(entries, 0.0);
  // The level set's padding: NaN costs and zero increments, as its unusable pairs (Settle).
  cost_d_.assign(entries, level_set_ ? std::nan("") : 0.0);
  least_increment_.assign(static_cast<std::size_t>(combinations_), 0.0);
  most_increment_.assign(static_cast<std::size_t>(combinations_), 0.0);
  interior_.assign(static_cast<std::size_t>(combinations_), 0);
  outside_.assign(entries, -kInf);
  usable_.assign(entries, 0);
  base_.assign(entries, 0);
  // A cell's four values (level set) are one 32-byte load: aligned, no load spans two lines.
  cells_.assign(static_cast<std::size_t>(nodes * (level_set_ ? 4 : 2) + 8), 0.0);
  const auto address = reinterpret_cast<std::uintptr_t>(cells_.data());
  cells_begin_ = cells_.data() + ((64 - address % 64) % 64) / sizeof(double);
  // Parts of the interleaving large enough that a part's start costs little against its work,
  // small enough that the threads share it.
  interleave_nodes_ = 512;
  interleave_parts_ = (nodes + interleave_nodes_ - 1) / interleave_nodes_;
  part_finite_.assign(static_cast<std::size_t>(interleave_parts_), 0);
  labels_.assign(static_cast<std::size_t>(grid.dims()), std::nan(""));
  const auto answers = static_cast<std::size_t>(combinations_ * nu_);
  next_.assign(answers * static_cast<std::size_t>(grid.dims()), 0.0);
  for (int64_t d = 0; d < combinations_ * grid.dims(); ++d) {
    next_ptrs_.push_back(next_.data() + d * nu_);
  }
  cost_.resize(answers);
  feasible_.resize(answers);

  const Axis& axis = grid.axis(continuous_);
  kernel_.lo = axis.lo();
  kernel_.hi = axis.hi();
  kernel_.inverse_step = axis.inverse_step();
  kernel_.last = axis.size() - 1;
  kernel_.stride = static_cast<int>(grid.stride(continuous_));
  kernel_.scale = OffGridScale(axis);
  kernel_.cells = cells_begin_;
  kernel_.infeasible = options.infeasible_cost;
}

bool NdShift::Ask(const Model& model, const Stage& stage, const InputTable& inputs) {
  const int k_next = stage.k + 1;
  if (!eligible_ || k_next >= problem_.num_stages) return false;
  const StateGrid& grid = problem_.grid;
  // The discrete states' limits at the next stage, once for all label combinations and inputs.
  const double tol = problem_.bound_tolerance;
  for (std::size_t j = 0; j < discrete_.size(); ++j) {
    discrete_lower_[j] = problem_.LowerBound(k_next, discrete_[j]) - tol;
    discrete_upper_[j] = problem_.UpperBound(k_next, discrete_[j]) + tol;
  }
  for (int64_t d = 0; d < combinations_; ++d) {
    int64_t rest = d;
    for (int i : discrete_) {
      const int size = grid.axis(i).size();
      labels_[static_cast<std::size_t>(i)] = grid.axis(i)[static_cast<int>(rest % size)];
      rest /= size;
    }
    const std::size_t offset = static_cast<std::size_t>(d * nu_);
    uint8_t* feasible = feasible_.data() + offset;
    std::fill_n(feasible, nu_, uint8_t{1});
    double* const* next = next_ptrs_.data() + d * grid.dims();
    // With no discrete state, a shift is an increment (Model::StateIncrement's contract).
    const bool offered =
        discrete_.empty()
            ? model.StateIncrement(stage, inputs.combinations(), inputs.stage_values(), next[0],
                                   cost_.data() + offset, feasible)
            : model.StateShift(stage, inputs.combinations(), inputs.stage_values(), labels_.data(),
                               next, cost_.data() + offset, feasible);
    if (!offered) return false;
  }
  if (!level_set_) {
    kernel_.lower = problem_.LowerBound(k_next, continuous_) - tol;
    kernel_.upper = problem_.UpperBound(k_next, continuous_) + tol;
  }
  return true;
}

void NdShift::SettlePart(int64_t part, const double* table, const double* level) {
  if (part < combinations_) {
    Settle(part);
    return;
  }
  const int64_t begin = (part - combinations_) * interleave_nodes_;
  const bool finite = InterleaveTables(
      table, level, begin, std::min(begin + interleave_nodes_, problem_.grid.num_nodes()));
  part_finite_[static_cast<std::size_t>(part - combinations_)] = finite ? 1 : 0;
}

bool NdShift::CellsFinite() const {
  uint8_t all = 1;
  for (uint8_t f : part_finite_) all &= f;
  return all != 0;
}

void NdShift::Settle(int64_t d) {
  const StateGrid& grid = problem_.grid;
  const std::size_t offset = static_cast<std::size_t>(d * padded_);
  const std::size_t answers = static_cast<std::size_t>(d * nu_);
  const double* const* next = next_ptrs_.data() + d * grid.dims();
  double least = kInf, most = -kInf;
  bool interior = true;
  for (int64_t c = 0; c < nu_; ++c) {
    const auto u = static_cast<std::size_t>(c);
    // NdKernelValues' rules for the discrete states, in state order.
    bool rejected = !UsablePair(feasible_[answers + u], cost_[answers + u]);
    double outside = -kInf;
    int64_t base = 0;
    for (std::size_t j = 0; j < discrete_.size(); ++j) {
      const int i = discrete_[j];
      const Axis& axis = grid.axis(i);
      double y = next[i][u];
      if (level_set_) {
        outside = std::max(outside, OffGrid(y, axis.lo(), axis.hi(), discrete_scale_[j]));
        y = std::clamp(y, axis.lo(), axis.hi());
      } else {
        rejected = rejected || !(y >= discrete_lower_[j] && y <= discrete_upper_[j]);
      }
      const int node = NodeOfLabel(axis, y);
      rejected = rejected || node < 0;
      base += std::max(node, 0) * grid.stride(i);
    }
    double increment = next[continuous_][u];
    double cost = cost_[answers + u];
    if (level_set_) {
      // The level set's kernel reads no mask: an unusable pair's NaN cost keeps it out, and its
      // zero increment (any number would do) keeps its next state on the axis.
      rejected = rejected || std::isnan(increment);
      if (rejected) {
        increment = 0.0;
        cost = std::nan("");
      }
      least = std::min(least, increment);
      most = std::max(most, increment);
      interior = interior && (rejected || outside <= 0.0);  // a rejected pair is never taken
    }
    increment_[offset + u] = increment;
    cost_d_[offset + u] = cost;
    usable_[offset + u] = rejected ? 0 : -1;
    base_[offset + u] = static_cast<int32_t>(base);
    outside_[offset + u] = outside;
  }
  // The padding: increment 0, outside -inf.
  least_increment_[static_cast<std::size_t>(d)] = nu_ < padded_ ? std::min(least, 0.0) : least;
  most_increment_[static_cast<std::size_t>(d)] = nu_ < padded_ ? std::max(most, 0.0) : most;
  interior_[static_cast<std::size_t>(d)] = interior ? 1 : 0;
}

bool NdShift::InterleaveTables(const double* table, const double* level, int64_t begin,
                               int64_t end) {
  const int64_t stride = kernel_.stride;
  // Only nodes that start a cell along the continuous axis are read.
  end = std::min(end, problem_.grid.num_nodes() - stride);
  double* out = cells_begin_;
  if (level_set_) {
    for (int64_t b = begin; b < end; ++b) {
      out[4 * b] = table[b];
      out[4 * b + 1] = table[b + stride];
      out[4 * b + 2] = level[b];
      out[4 * b + 3] = level[b + stride];
    }
  } else {
    for (int64_t b = begin; b < end; ++b) {
      out[2 * b] = table[b];
      out[2 * b + 1] = table[b + stride];
    }
  }
  // The values the range read, and those between them: a superset, still of this table.
  const int64_t read = end > begin ? end - begin + stride : 0;
  return AllFinite(table + begin, read) && (!level_set_ || AllFinite(level + begin, read));
}

NdShiftInputs NdShift::InputsOf(int64_t node) const {
  const std::size_t offset =
      static_cast<std::size_t>(combination_of_node_[static_cast<std::size_t>(node)] * padded_);
  NdShiftInputs in;
  in.increment = increment_.data() + offset;
  in.cost = cost_d_.data() + offset;
  in.usable = usable_.data() + offset;
  in.base = base_.data() + offset;
  in.outside = outside_.data() + offset;
  in.count = nu_;
  in.padded = padded_;
  const auto d = static_cast<std::size_t>(combination_of_node_[static_cast<std::size_t>(node)]);
  in.least_increment = least_increment_[d];
  in.most_increment = most_increment_[d];
  in.interior = interior_[d] != 0;
  in.finite = CellsFinite();
  in.alone = discrete_.empty();
  return in;
}

}  // namespace dpem::dp::detail
