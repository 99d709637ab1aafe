// Solver options. Every field has a default; Validate names the first bad one.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dpem/dp/checkpoint.hpp"

namespace dpem::dp {

class Distribution;  // dpem/dp/distribution.hpp

enum class Interpolation {
  kLinear,   // multilinear interpolation of the cost-to-go in all states
  kNearest,  // the cost-to-go of the nearest grid node
};

enum class ForwardMode {
  // Interpolate the stored optimal input at the continuous state (continuous inputs
  // multilinearly, discrete ones from the nearest node). Needs only the policy tables, but the
  // interpolated inputs drift: near an active final box the run often ends just outside it.
  kInterpolatePolicy,
  // Re-optimize each stage against the stored cost-to-go at the continuous state, and choose the
  // last stages' inputs by exact enumeration (see Options::exact_final_stages), so that the run
  // lands inside the final box whenever some input sequence from the grid does. Stores the
  // cost-to-go of every stage (memory: stages x nodes x 8 bytes). The default.
  kReoptimize,
};

enum class Implementation {
  kSet,     // the model evaluated over blocks of pairs, with the vectorized sweep
  kScalar,  // one (x, u) pair at a time, as in the book's Appendix III; the reference
};

// How the final-state constraint is treated at the edge of the feasible region.
enum class Boundary {
  // Infeasible points carry infeasible_cost; interpolating next to them makes the edge of the
  // feasible region ragged by up to a cell per stage.
  kNone,
  // The boundary-line method (one state; Sundstroem, Ambuehl & Guzzella 2010): the lowest and
  // highest state from which the final box can be reached are found stage by stage and used as
  // exact interpolation nodes; states outside them are infeasible.
  kLine,
  // The level-set method (any number of states; Elbert, Ebbesen & Guzzella 2013): a second table,
  // the distance to the final box (<= 0 inside), is carried backward and decides feasibility,
  // while the cost-to-go stays finite beyond the edge.
  kLevelSet,
};

// Where the final box is checked at the last stage.
enum class FinalConstraint {
  // On the continuous next state: a next state inside the box (within the bound tolerance) is
  // feasible, one outside is not, wherever the grid nodes lie. The level set's V_N is the exact
  // distance at the continuous state.
  kContinuous,
  // On the grid nodes, as ETH's DPM does: J_N is a table over the nodes (the terminal cost inside
  // the box, infeasible_cost outside), interpolated like every cost-to-go, and the level set's V_N
  // is the distance at the nodes, interpolated. With a finite infeasible_cost (DPM's MyInf) the
  // penalty mixes into next states between an inside and an outside node, as in DPM. Coarser than
  // kContinuous (the box edge is resolved to a cell); for reproducing DPM's numbers.
  kNodes,
};

struct Options {
  Interpolation interpolation = Interpolation::kLinear;
  ForwardMode forward = ForwardMode::kReoptimize;
  Implementation implementation = Implementation::kSet;

  // Cost of an infeasible point: +inf (the default; interpolation never mixes it into a finite
  // value), or a finite positive penalty as DPM's MyInf. With a penalty, a cost-to-go of at least
  // the penalty counts as infeasible.
  double infeasible_cost = std::numeric_limits<double>::infinity();

  // Threads of the backward sweep; 0 takes OpenMP's default (all cores). Results do not depend
  // on it: ties between inputs go to the lowest input index.
  int num_threads = 0;

  // Fewer threads for small stages: at most one thread per this many (x, u) pairs of a stage, so
  // that the per-stage synchronization never costs more than the work it shares (on a loaded
  // machine a waiting thread can otherwise stall a whole stage). 0 uses every thread regardless.
  int64_t min_pairs_per_thread = 16384;

  // Called after every stage of the backward sweep with (stages done, stages in all), from the
  // calling thread; for progress bars. Empty: not called.
  std::function<void(int, int)> progress;

  // Use the specialized kernels where they apply (one state on a uniform axis). They compute
  // bitwise the same as the general code; false forces the general code, for tests and benchmarks.
  bool fast_paths = true;

  // Keep the cost-to-go table of every stage in the solution (forced by kReoptimize).
  bool store_cost_to_go = false;

  // Pairs per block of the set implementation: states are taken in groups of
  // max(1, block_pairs / inputs) so that a block's arrays stay in cache.
  int64_t block_pairs = 8192;

  // Refuse a problem whose tables and workspace would need more bytes than this; 0 means the
  // memory available when the solve starts (AvailableMemoryBytes: MemAvailable, lowered to the
  // cgroup's limit), not the machine's total, much of which other processes may hold.
  int64_t memory_limit_bytes = 0;

  // Treatment of the final-state constraint: none, the boundary line (one state only; a problem
  // with more states is refused naming this field) or the level set.
  Boundary boundary = Boundary::kNone;

  // Boundary line: the search for a line stops when it is bracketed to within this fraction of
  // the state grid's span (the returned state is the feasible end of the bracket).
  double line_tolerance = 1e-10;

  // Boundary line: at most this many secant or bisection steps per line and stage, after the
  // bracket has been narrowed to one grid cell.
  int line_max_iterations = 60;

  // Boundary line: spread the state grid's points evenly between the two lines at every stage
  // (so all points are feasible and the model sees arbitrary states), instead of keeping the fixed
  // grid with the lines as two extra nodes.
  bool respace_between_lines = false;

  // Where the final box is checked at the last stage (see FinalConstraint). kNodes works with
  // boundary none and the level set; the boundary line refuses it.
  FinalConstraint final_constraint = FinalConstraint::kContinuous;

  // Maximize J instead of minimizing it (a harvest, a profit): the model's stage costs and the
  // terminal cost are rewards. Internally the solver minimizes -J, so the stored cost-to-go and
  // level-set tables of a maximizing solve hold -J_k; Solution::cost and cost_to_go_initial are
  // given as rewards. An infeasible point is still infeasible (not a reward of -inf).
  bool maximize = false;

  // Forward run, where a final box is given: the inputs of the last this many stages are chosen by
  // enumerating every sequence of grid inputs over them, with the final box checked exactly on the
  // continuous final state, instead of by the policy or the interpolated cost-to-go (whose
  // interpolated distance to the box can say "reachable" where no input is). The sequence of least
  // cost that lands in the box wins (ties to the lowest indices); where none lands, the one that
  // ends closest to the box. It costs nu + nu^2 + ... + nu^L pairs per stage; L is lowered until
  // that is at most 2e7. 0 switches it off; at most 3.
  int exact_final_stages = 2;

  // Save the backward sweep's state every few stages, and continue a killed sweep from it (the
  // set implementation; the result is the same bytes as an uninterrupted sweep's).
  CheckpointOptions checkpoint;

  // One problem over several processes (MPI ranks; see dpem/dp/distribution.hpp): every process
  // calls Solve with the same problem and options and its own rank's Distribution; each
  // evaluates its slab of the nodes and keeps the policy and stored cost-to-go of that slab, the
  // tables of every stage are exchanged, and every process runs the same forward simulation. The
  // solution is the same bytes as one process's. The set implementation, boundary none or the
  // level set, no checkpoint. Null: one process.
  std::shared_ptr<Distribution> distribution;

  // Describes the first bad field by name, or returns "" when all are valid.
  std::string Validate() const;
};

// One vocabulary for the enums of the options: the command line, Python, summary.json and every
// message use these spellings. The first spelling of a value is the one written; the others
// (such as "interpolate-policy", the enum's own name) are read as well.
template <class E>
struct Spelling {
  const char* name;
  E value;
};
// Every spelling of E, the written ones first (one per value, in the enum's order).
template <class E>
std::span<const Spelling<E>> Spellings();
template <>
std::span<const Spelling<Interpolation>> Spellings();  // linear, nearest
template <>
std::span<const Spelling<ForwardMode>> Spellings();  // interpolate, reoptimize; interpolate-policy
template <>
std::span<const Spelling<Implementation>> Spellings();  // set, scalar
template <>
std::span<const Spelling<Boundary>> Spellings();  // none, line, levelset
template <>
std::span<const Spelling<FinalConstraint>> Spellings();  // continuous, nodes

const char* ToString(Interpolation v);
const char* ToString(ForwardMode v);
const char* ToString(Implementation v);
const char* ToString(Boundary v);
const char* ToString(FinalConstraint v);

// The value of any spelling; nullopt when there is none of that name.
template <class E>
std::optional<E> FromString(std::string_view name) {
  for (const Spelling<E>& s : Spellings<E>()) {
    if (name == s.name) return s.value;
  }
  return std::nullopt;
}

// Every spelling of E, for a command line's choices ("linear", "nearest").
template <class E>
std::vector<std::string> SpellingNames() {
  std::vector<std::string> names;
  for (const Spelling<E>& s : Spellings<E>()) names.emplace_back(s.name);
  return names;
}

// "one of 'linear', 'nearest'": the written spellings, for messages.
template <class E>
std::string Choices() {
  std::string out = "one of ";
  bool first = true;
  for (const Spelling<E>& s : Spellings<E>()) {
    if (std::string_view(ToString(s.value)) != s.name) continue;  // an alias
    out += (first ? "'" : ", '") + std::string(s.name) + "'";
    first = false;
  }
  return out;
}

}  // namespace dpem::dp
