// A controller that applies one fixed input at every stage: the simplest causal strategy, for
// tests of the forward simulator's rules.
#pragma once

#include <span>
#include <string>

#include "dpem/dp.hpp"

namespace dpem::dp::testing {

class ConstantInput final : public Controller {
 public:
  explicit ConstantInput(double u) : u_(u) {}
  std::string name() const override { return "constant"; }
  bool Decide(const Stage&, std::span<const double>, StageEvaluator&,
              std::span<double> u) override {
    u[0] = u_;
    return true;
  }

 private:
  double u_;
};

}  // namespace dpem::dp::testing
