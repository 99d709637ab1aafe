// The set implementation of the backward sweep: the model is evaluated over blocks of
// (states x all input combinations), threads take blocks, and every buffer is sized once.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "detail/backward.hpp"
#include "detail/group_fill.hpp"
#include "detail/input_table.hpp"
#include "detail/line_search.hpp"
#include "detail/nd_shift.hpp"
#include "detail/node_minimizer.hpp"
#include "detail/one_state_level.hpp"
#include "detail/point_evaluator.hpp"
#include "detail/stage_rows.hpp"
#include "detail/stage_tables.hpp"
#include "detail/sweep_checkpoint.hpp"

namespace dpem::dp::detail {

namespace {

// One thread's buffers for a block of at most `capacity` pairs (`states` states). Aligned and
// built by its own thread (see BackwardSet): the minimizer writes its small scratch arrays at
// every pair, and sharing a cache line with another thread's would serialize the threads.
struct alignas(64) Workspace {
  Workspace(const Problem& problem, const Options& options, int64_t states, int64_t capacity)
      : minimizer(problem, options) {
    const int n = problem.grid.dims();
    const auto cap = static_cast<std::size_t>(capacity);
    if (problem.model->reads_pair_states()) {
      x.assign(static_cast<std::size_t>(n), std::vector<double>(cap));
    }
    x_next.assign(static_cast<std::size_t>(n), std::vector<double>(cap));
    cost.resize(cap);
    feasible.resize(cap);
    node_values.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      if (!x.empty()) x_ptrs.push_back(x[static_cast<std::size_t>(i)].data());
      x_next_ptrs.push_back(x_next[static_cast<std::size_t>(i)].data());
    }
    block_states.assign(static_cast<std::size_t>(n),
                        std::vector<double>(static_cast<std::size_t>(states)));
    for (auto& v : block_states) block_state_ptrs.push_back(v.data());
    prepared.resize(static_cast<std::size_t>(problem.model->num_node_values() * states));
  }

  static int64_t Bytes(const Problem& problem, int64_t states, int64_t capacity) {
    const int64_t dims = problem.grid.dims();
    const int64_t pair_states = problem.model->reads_pair_states() ? dims : 0;
    const int num_prepared = problem.model->num_node_values();
    return capacity * ((pair_states + dims + 1) * 8 + 1) + states * (dims + num_prepared) * 8;
  }

  std::vector<std::vector<double>> x, x_next;  // x: none unless the model reads pair states
  std::vector<double> cost;
  std::vector<uint8_t> feasible;
  std::vector<double> node_values;  // one point's state
  std::vector<const double*> x_ptrs;
  std::vector<double*> x_next_ptrs;
  // The block's states once each (PairSet::group_states, Model::PrepareNodes), and what
  // PrepareNodes computed for them.
  std::vector<std::vector<double>> block_states;
  std::vector<const double*> block_state_ptrs;
  std::vector<double> prepared;
  NodeMinimizer minimizer;
};

int64_t PointsPerStage(const Problem& problem, const Options& options) {
  const bool fixed_lines = options.boundary == Boundary::kLine && !options.respace_between_lines;
  return problem.grid.num_nodes() + (fixed_lines ? 2 : 0);
}

// The points this process evaluates per stage: all, or its slab (Options::distribution).
int64_t OwnPoints(const Problem& problem, const Options& options) {
  if (!options.distribution) return PointsPerStage(problem, options);
  const int rank = options.distribution->rank();
  const std::vector<int64_t> slabs =
      NodeSlabs(problem.grid.num_nodes(), options.distribution->size());
  return slabs[static_cast<std::size_t>(rank) + 1] - slabs[static_cast<std::size_t>(rank)];
}

// Nodes per chunk of a stage on the discrete-shift path (NdShift), whose nodes need no per-pair
// arrays: up to 8192 pairs (about 10 microseconds), so that the threads finish a stage within a
// chunk of each other; a multiple of 8 nodes where it can be, so that two threads' chunks share
// fewer cache lines of the tables they write. Options::block_pairs, where smaller, lets the
// tests cut a stage into many. (2048 pairs, the chunks' claims and set-up cost more than the
// threads' uneven ends: 3 states on 2 threads took 0.42 to 0.48 s against 0.40 to 0.41 s, and
// 4096 or 16384 pairs were in between.)
int64_t NdShiftChunk(const Options& options, int64_t nu) {
  const int64_t nodes = std::max<int64_t>(1, std::min<int64_t>(options.block_pairs, 8192) / nu);
  return nodes >= 8 ? nodes / 8 * 8 : nodes;
}

// States per block: as many as block_pairs allows, and with several threads spread evenly over a
// multiple of the thread count of blocks no larger, so that the threads end a stage together
// (1001 states in blocks of 40 were 25 full blocks and one of a state: one thread idle for most
// of a block at the end of every stage).
int64_t StatesPerBlock(const Problem& problem, const Options& options, int threads) {
  const int64_t nu = problem.inputs.num_combinations();
  const int64_t points = std::max<int64_t>(1, OwnPoints(problem, options));
  const int64_t most = std::clamp<int64_t>(options.block_pairs / nu, 1, points);
  if (threads <= 1) return most;
  const int64_t blocks = ((points + most - 1) / most + threads - 1) / threads * threads;
  return std::max<int64_t>(1, (points + blocks - 1) / blocks);
}

}  // namespace

BackwardFootprint EstimateFootprint(const Problem& problem, const Options& options, int threads,
                                    bool store_tables) {
  BackwardFootprint f;
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t nu = problem.inputs.num_combinations();
  f.states_per_block = StatesPerBlock(problem, options, threads);
  const int64_t capacity = f.states_per_block * nu;
  const int64_t table_sets = options.boundary == Boundary::kLevelSet ? 2 : 1;  // J, and V
  // Distributed, a process keeps the policy and stored stages of its slab, and the whole of two
  // stages to interpolate and exchange.
  const int64_t own = options.distribution ? OwnPoints(problem, options) : nodes;
  const int64_t stage_bytes =
      options.distribution ? 2 * nodes * 8 + (store_tables ? problem.num_stages + 1 : 0) * own * 8
                           : (store_tables ? problem.num_stages + 1 : 2) * nodes * 8;
  f.table_bytes = PolicyTable::BytesFor(problem.num_stages, own, nu) +
                  table_sets * (stage_bytes + nodes * 8) +  // J_0 (V_0) kept
                  StageTables::ExchangeBytes(problem, options) +
                  StageRows::BytesFor(problem, options);
  if (options.boundary == Boundary::kLine) f.table_bytes += (problem.num_stages + 1) * 6 * 8;
  f.workspace_bytes =
      threads *
          (Workspace::Bytes(problem, f.states_per_block, capacity) +
           NdMinimizer::CellBytes(problem, options) + OneStateLevel::Bytes(problem, options)) +
      InputTable::Bytes(problem, capacity) +
      (options.boundary == Boundary::kLine ? LineSearch::Bytes(problem) : 0) +
      (problem.grid.dims() == 1 && options.fast_paths && options.boundary != Boundary::kLevelSet
           ? nu * 17
           : 0) +  // shifts
      NdShift::Bytes(problem, options);
  return f;
}

BackwardResult BackwardSet(const Problem& problem, const Options& options, int threads,
                           bool store_tables) {
  const Model& model = *problem.model;
  const int n_stages = problem.num_stages;
  const int dims = problem.grid.dims();
  const int64_t nu = problem.inputs.num_combinations();
  const int64_t states_per_block = StatesPerBlock(problem, options, threads);
  const int64_t capacity = states_per_block * nu;
  StageTables tables(problem, options, store_tables);
  // The points of this process: every point, or its slab of the nodes.
  Distribution* const distribution = options.distribution.get();
  const int64_t first_point = tables.first_point();
  const int64_t end_point = distribution ? tables.end_point() : PointsPerStage(problem, options);
  const int64_t num_blocks = (end_point - first_point + states_per_block - 1) / states_per_block;

  InputTable inputs(problem, capacity);
  // Each thread allocates its own workspace, so that its buffers come from that thread's
  // allocator arena and pages: none shares a cache line with another thread's.
  std::vector<std::unique_ptr<Workspace>> workspaces(static_cast<std::size_t>(threads));
  std::exception_ptr setup_error;
#pragma omp parallel num_threads(threads)
  {
    try {
      workspaces[static_cast<std::size_t>(omp_get_thread_num())] =
          std::make_unique<Workspace>(problem, options, states_per_block, capacity);
    } catch (...) {
#pragma omp critical(dpem_backward_setup)
      if (!setup_error) setup_error = std::current_exception();
    }
  }
  if (setup_error) std::rethrow_exception(setup_error);
  for (auto& w : workspaces) {  // a thread the runtime did not start
    if (!w) w = std::make_unique<Workspace>(problem, options, states_per_block, capacity);
  }
  tables.FillTerminal(workspaces[0]->minimizer);
  BoundaryLines* lines = tables.lines();
  // The lines' own buffers (one state over all inputs), only for the boundary line.
  std::optional<PointEvaluator> line_evaluator;
  std::optional<LineSearch> line_search;
  if (lines != nullptr) {
    line_evaluator.emplace(problem, inputs, false);
    line_search.emplace(problem, options, *line_evaluator, inputs);
  }
  const StagePoints& stage_points = tables.points();
  // A shift model's stage (Model::StateIncrement): the increments, costs and feasibility of all
  // combinations, shared by the threads; the fast path then needs no Evaluate. (With the level
  // set, NdShift asks for them.)
  const bool shift_capable =
      dims == 1 && options.fast_paths && options.boundary != Boundary::kLevelSet;
  std::vector<double> shift_increment(shift_capable ? static_cast<std::size_t>(nu) : 0);
  std::vector<double> shift_cost(shift_increment.size());
  std::vector<uint8_t> shift_feasible(shift_increment.size());
  // The same with discrete states (Model::StateShift).
  NdShift nd_shift(problem, options);

  std::atomic<bool> abort{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  int infeasible_stage = -1;
  int unreachable_stage = -1;
  int64_t pairs = 0;
  // A resumed sweep starts after the checkpoint's stage, with its tables and counts.
  SweepCheckpoint checkpoint(problem, options, store_tables);
  const SweepCounters resumed = checkpoint.Restore(tables);
  if (resumed.done_stage >= 0) {
    unreachable_stage = resumed.unreachable_stage;
    pairs = resumed.pairs;
    if (line_evaluator) line_evaluator->SetCounts(resumed.line_pairs, resumed.line_points);
  }
  const int first_stage = resumed.done_stage >= 0 ? resumed.done_stage - 1 : n_stages - 1;

  // One parallel region per stage keeps the control flow serial and simple; its start-up cost
  // (microseconds) is small against a stage's work. The lines of a stage are found first, on
  // this thread, since the points of the stage depend on them.
  for (int k = first_stage; k >= 0; --k) {
    const Stage stage = problem.StageAt(k);
    inputs.Prepare(stage);
    if (lines != nullptr && !line_search->Advance(stage, lines)) {
      infeasible_stage = k;
      break;
    }
    LineStage next_line;
    const bool use_line = lines != nullptr && k + 1 < n_stages;
    if (use_line) next_line = LineStage::At(*lines, k + 1);
    const bool shift =
        shift_capable &&
        model.StateIncrement(stage, inputs.combinations(), inputs.stage_values(),
                             shift_increment.data(), shift_cost.data(), shift_feasible.data());
    const double* next_table = tables.table(k + 1);
    const double* next_level = tables.level(k + 1);
    const bool nd_shifted = nd_shift.Ask(model, stage, inputs);
    int64_t feasible_points = 0, input_points = 0;

    if (nd_shifted) {
      // The stage's preparation and its nodes in one parallel region, as one list of tasks that
      // the threads claim in order: first the parts of the preparation (a label combination to
      // settle, a range of the tables to interleave), then the nodes in chunks small enough that
      // the threads end the stage together. Done by one thread, the preparation left the others
      // waiting; behind a barrier, a thread the machine's other work took away stalled the
      // other twice a stage. A node reads all of its combination's inputs and any cell, so a
      // chunk waits for the parts still in hand (every part was claimed before it, by a thread
      // that is doing it): a few microseconds at most, where a barrier waited for the slowest.
      const int64_t nodes = end_point - first_point;  // the stage's points of this process
      const int64_t chunk = NdShiftChunk(options, nu);
      const int64_t num_chunks = (nodes + chunk - 1) / chunk;
      const int64_t parts = nd_shift.num_parts();
      const int64_t tasks = parts + num_chunks;
      struct alignas(64) Counter {
        std::atomic<int64_t> value{0};
      };
      Counter next_task, parts_done;
#pragma omp parallel num_threads(threads) reduction(+ : feasible_points, input_points)
      {
        Workspace& ws = *workspaces[static_cast<std::size_t>(omp_get_thread_num())];
        for (;;) {
          const int64_t task = next_task.value.fetch_add(1, std::memory_order_relaxed);
          if (task >= tasks) break;
          if (task < parts) {
            // Counted done even when it fails, so that no thread waits for it forever; the
            // error then ends the stage.
            try {
              nd_shift.SettlePart(task, next_table, next_level);
            } catch (...) {
              std::lock_guard<std::mutex> lock(error_mutex);
              if (!error) error = std::current_exception();
              abort = true;
            }
            parts_done.value.fetch_add(1, std::memory_order_release);
            continue;
          }
          for (int spins = 0; parts_done.value.load(std::memory_order_acquire) < parts; ++spins) {
            if (spins >= 64) std::this_thread::yield();  // the part's thread lost its core
          }
          if (abort) continue;
          try {
            ws.minimizer.SetStage(k + 1, next_table, next_level, nullptr);
            const int64_t c = task - parts;
            const int64_t end = first_point + std::min(nodes, (c + 1) * chunk);
            for (int64_t node = first_point + c * chunk; node < end; ++node) {
              const NodeResult r =
                  ws.minimizer.MinimizeNdShift(nd_shift, node, nd_shift.ContinuousValue(node));
              const double* x = nd_shift.NodeValues(node);
              const int flags =
                  tables.Commit(k, node, tables.ApplyRules(k, node, x, r, ws.minimizer.level()));
              feasible_points += (flags & StageTables::kFeasible) ? 1 : 0;
              input_points += (flags & StageTables::kHasInput) ? 1 : 0;
            }
          } catch (...) {
            std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) error = std::current_exception();
            abort = true;
          }
        }
      }
      pairs += nodes * nu;
    } else {
      // The other paths: blocks of states, each evaluated and minimized by one thread.
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(+ : feasible_points, input_points, pairs)
      for (int64_t b = 0; b < num_blocks; ++b) {
        if (abort) continue;
        Workspace& ws = *workspaces[static_cast<std::size_t>(omp_get_thread_num())];
        try {
          ws.minimizer.SetStage(k + 1, next_table, next_level, use_line ? &next_line : nullptr);
          const int64_t first = first_point + b * states_per_block;
          const int64_t count = std::min(states_per_block, end_point - first);
          const int64_t size = count * nu;
          auto commit_at = [&](int64_t point, const double* x, const NodeResult& r) {
            const NodeResult ruled = tables.ApplyRules(k, point, x, r, ws.minimizer.level());
            const int flags = tables.Commit(k, point, ruled);
            feasible_points += (flags & StageTables::kFeasible) ? 1 : 0;
            input_points += (flags & StageTables::kHasInput) ? 1 : 0;
          };
          auto commit = [&](int64_t point, const NodeResult& r) {
            commit_at(point, ws.node_values.data(), r);
          };
          if (shift && ws.minimizer.fast_path()) {
            for (int64_t s = 0; s < count; ++s) {
              stage_points.Values(k, first + s, ws.node_values.data());
              commit(first + s,
                     ws.minimizer.MinimizeShift(ws.node_values[0], shift_increment.data(),
                                                shift_cost.data(), shift_feasible.data(), nu));
            }
            pairs += size;
            continue;
          }
          const bool pair_states = !ws.x.empty();
          for (int64_t s = 0; s < count; ++s) {
            stage_points.Values(k, first + s, ws.node_values.data());
            for (int i = 0; i < dims; ++i) {
              ws.block_states[static_cast<std::size_t>(i)][static_cast<std::size_t>(s)] =
                  ws.node_values[static_cast<std::size_t>(i)];
            }
          }
          for (int i = 0; i < dims && pair_states; ++i) {
            FillGroups(ws.block_states[static_cast<std::size_t>(i)].data(), count, nu,
                       ws.x[static_cast<std::size_t>(i)].data());
          }
          std::fill_n(ws.feasible.data(), size, uint8_t{1});
          PairSet set = inputs.Pairs(size, count);
          set.group_states = ws.block_state_ptrs.data();
          if (!ws.prepared.empty()) {
            model.PrepareNodes(stage, StateSet{count, ws.block_state_ptrs.data()},
                               ws.prepared.data());
            set.node_values = ws.prepared.data();
            set.node_values_stride = count;
          }
          set.x = pair_states ? ws.x_ptrs.data() : nullptr;
          set.x_next = ws.x_next_ptrs.data();
          set.cost = ws.cost.data();
          set.feasible = ws.feasible.data();
          model.Evaluate(stage, set);
          pairs += size;

          for (int64_t s = 0; s < count; ++s) {
            const int64_t point = first + s;
            for (int i = 0; i < dims; ++i) {  // the point's state, as the block holds it
              ws.node_values[static_cast<std::size_t>(i)] =
                  ws.block_states[static_cast<std::size_t>(i)][static_cast<std::size_t>(s)];
            }
            commit(point, ws.minimizer.Minimize(ws.x_next_ptrs.data(), ws.cost.data(),
                                                ws.feasible.data(), s * nu, nu));
          }
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          abort = true;
        }
      }
    }
    if (distribution != nullptr) {
      // The stage's verdicts are those of all processes, and so are its tables (one collective);
      // every process stops where any has failed, so that none waits for the others for ever.
      int64_t counts[StageTables::kExchangeCounters] = {feasible_points, input_points,
                                                        error ? 1 : 0};
      tables.Exchange(k, counts);
      feasible_points = counts[0];
      input_points = counts[1];
      if (counts[2] > 0 && !error) {
        error = std::make_exception_ptr(std::runtime_error(
            "process " + std::to_string(distribution->rank()) + " stopped at stage " +
            std::to_string(k) + ", where another process's evaluation failed"));
      }
    }
    if (error) break;
    if (feasible_points == 0 && unreachable_stage < 0) unreachable_stage = k;
    if (input_points == 0) {
      infeasible_stage = k;
      break;
    }
    if (checkpoint.Due(k)) {
      const int64_t line_pairs = line_evaluator ? line_evaluator->pairs_evaluated() : 0;
      const int64_t line_points = line_evaluator ? line_evaluator->points_evaluated() : 0;
      checkpoint.Save({k, unreachable_stage, pairs, line_pairs, line_points}, tables);
    }
    if (options.progress) options.progress(n_stages - k, n_stages);
  }
  if (error) std::rethrow_exception(error);

  const int64_t workspace_bytes =
      EstimateFootprint(problem, options, threads, store_tables).workspace_bytes;
  const int64_t line_pairs = line_evaluator ? line_evaluator->pairs_evaluated() : 0;
  if (distribution != nullptr) distribution->Sum(&pairs, 1);  // every process's pairs
  BackwardResult result =
      tables.Finish(infeasible_stage, unreachable_stage, pairs + line_pairs, workspace_bytes);
  result.line_evaluations = line_evaluator ? line_evaluator->points_evaluated() : 0;
  result.resumed_stage = resumed.done_stage;
  result.checkpoints_written = checkpoint.written();
  return result;
}

}  // namespace dpem::dp::detail
