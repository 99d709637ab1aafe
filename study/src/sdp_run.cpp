// Compiled where dpem::sdp is built: study's sources are taken whole from src/.
#ifdef DPEM_HAVE_SDP

#include "dpem/study/sdp_run.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dpem/controllers/registry.hpp"
#include "dpem/models/data_error.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/sdp/controller.hpp"
#include "dpem/sdp/linear_system.hpp"
#include "dpem/study/assemble.hpp"
#include "dpem/study/run_error.hpp"

namespace dpem::study {

namespace {

// The request's spellings as the solver's options (CLI11 and the run file have checked them).
sdp::SdpTrainOptions SdpTrainOptionsOf(const SdpRequest& r) {
  sdp::SdpTrainOptions o;
  o.driver.feature = r.feature == "power" || r.feature == "wheel_power"
                         ? sdp::DriverFeature::kWheelPower
                         : sdp::DriverFeature::kAcceleration;
  o.driver.speed_step = r.speed_step;
  o.driver.acceleration_step = r.acceleration_step;
  o.driver.power_step = r.power_step;
  o.problem.grids = r.grids;
  o.problem.criterion =
      r.criterion == "average" ? sdp::Criterion::kAverage : sdp::Criterion::kDiscounted;
  o.problem.discount = r.discount;
  if (r.soc_value >= 0.0) o.problem.soc_value = r.soc_value;
  o.problem.soc_quadratic = r.soc_quadratic;
  o.soc_value_from_dp = r.soc_value_from_dp;
  o.method = r.method == "vi" || r.method == "value_iteration" ? sdp::SdpMethod::kValueIteration
                                                               : sdp::SdpMethod::kPolicyIteration;
  sdp::ParseLinearSolver(r.linear_solver, &o.solver.linear_solver);
  o.solver.backend = r.backend == "graphblas" ? sdp::ValueIterationBackend::kGraphBlas
                                              : sdp::ValueIterationBackend::kNative;
  o.solver.tolerance = r.tolerance;
  o.solver.num_threads = r.threads;
  return o;
}

}  // namespace

SdpRun SdpBuiltin(const problems::PowertrainProblem& problem, const SdpRequest& request,
                  std::function<void(const sdp::IterationRecord&)> on_iteration) {
  const auto* hev = dynamic_cast<const problems::ParallelHevProblem*>(&problem);
  if (hev == nullptr) {
    throw RunError("sdp: stochastic DP supports the parallel problem so far, not '" +
                   problem.name() + "'");
  }
  std::vector<models::Cycle> training;
  for (const std::string& name : controllers::SplitNames(request.train_cycles)) {
    training.push_back(LoadCycle(name));
  }
  if (training.empty()) throw RunError("--train-cycles: no cycle given");
  // Before the training, so that a misspelt cycle does not wait for it.
  SdpRun out;
  if (!request.cycle.empty()) out.cycle = LoadCycle(request.cycle);

  sdp::SdpTrainOptions options = SdpTrainOptionsOf(request);
  options.solver.callback = std::move(on_iteration);
  sdp::SdpResult& result = out.result;
  try {
    result = sdp::TrainSdp(*hev, training, options);
  } catch (const base::ConfigError& e) {
    throw RunError(e.what());
  } catch (const models::DataError& e) {
    throw RunError(e.what());
  } catch (const std::invalid_argument& e) {
    throw RunError(e.what());
  }
  if (result.solution.status == sdp::Status::kInvalidInput) {
    throw RunError(result.solution.message);
  }
  if (result.solution.status == sdp::Status::kTooLarge) return out;
  if (request.cycle.empty() || !result.policy) return out;

  out.problem = BuildOrThrow(*hev, out.cycle, {});
  const sdp::SdpControllerMode mode =
      request.mode == "table" ? sdp::SdpControllerMode::kTable : sdp::SdpControllerMode::kLookahead;
  sdp::SdpController controller(result.policy, mode);
  out.run = dp::Simulate(out.problem, controller);
  out.summary = problems::SummarizeSimulation(*hev, out.cycle, out.problem, out.run, "sdp");
  out.summary_json = out.summary.ToJson();
  out.summary_json["options"] = {{"mode", request.mode},
                                 {"unseen_stages", controller.unseen_stages()},
                                 {"table_fallbacks", controller.table_fallbacks()},
                                 {"training_cycles", result.training_cycles}};
  out.statistics_extra["evaluation"] = out.summary_json;
  out.evaluated = true;
  return out;
}

}  // namespace dpem::study

#endif  // DPEM_HAVE_SDP
