#include "detail/soc_box.hpp"

#include <cmath>

namespace dpem::problems::detail {

void SetSocBoxAndStart(const SocConfig& soc, int num_states, dp::Problem* problem) {
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(num_states, -INFINITY);
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(num_states, INFINITY);
  lower(0) = soc.final_min;
  upper(0) = soc.final_max;
  problem->final_lower = lower;
  problem->final_upper = upper;
  problem->initial_state = Eigen::VectorXd::Zero(num_states);
  problem->initial_state(0) = soc.initial;
}

}  // namespace dpem::problems::detail
