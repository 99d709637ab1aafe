#include "dpem/sdp/compare_entry.hpp"

#include <memory>
#include <utility>

#include "dpem/problems/traits.hpp"
#include "dpem/sdp/prepare.hpp"

namespace dpem::sdp {

controllers::ControllerEntry SdpCompareEntry(std::vector<models::Cycle> training_cycles,
                                             std::string training_names, SdpTrainOptions options) {
  controllers::ControllerEntry e;
  e.name = "sdp";
  const std::string trained_on =
      training_cycles.empty()
          ? std::string("the compared cycle")
          : (training_names.empty() ? std::string("the training cycles") : training_names);
  e.description = "stochastic DP, a causal policy from a Markov driver model of " + trained_on;
  // PrepareSdpController builds its Markov problem from a parallel HEV's parameters.
  e.needs.soc = true;
  e.needs.fuel = true;
  e.needs.traits = {problems::traits::kParallelDrivetrain};
  auto cycles = std::make_shared<const std::vector<models::Cycle>>(std::move(training_cycles));
  e.prepare = [cycles, trained_on, options](const controllers::ControllerContext& c) {
    const std::vector<models::Cycle> own = {*c.cycle};
    PreparedSdp p = PrepareSdpController(*c.problem, cycles->empty() ? own : *cycles, options);
    controllers::PreparedController out;
    out.setup_seconds = p.setup_seconds;
    out.note = "trained on " + trained_on + ": " + p.note;
    out.details = std::move(p.details);
    if (!p.controller) {
      out.status = dp::Status::kInfeasible;
      out.message = p.error;
      return out;
    }
    out.controller = std::move(p.controller);
    return out;
  };
  return e;
}

controllers::ControllerRegistry ControllersWithSdp(std::vector<models::Cycle> training_cycles,
                                                   std::string training_names,
                                                   SdpTrainOptions options) {
  controllers::ControllerRegistry r = controllers::BuiltinControllers();
  r.Add(SdpCompareEntry(std::move(training_cycles), std::move(training_names), std::move(options)));
  return r;
}

}  // namespace dpem::sdp
