// The eco-driving problem as a dp::Model over distance (see eco_driving.hpp for the equations):
// every pair's dynamics depend on its speed, so there is no input-only part to split off; the
// route's grade is per stage (the exogenous column 0).
#pragma once

#include <string>
#include <vector>

#include "dpem/dp/model.hpp"
#include "dpem/models/battery.hpp"
#include "dpem/models/electric_machine.hpp"
#include "dpem/problems/eco_driving.hpp"

namespace dpem::problems::detail {

class EcoDrivingModel final : public dp::Model {
 public:
  explicit EcoDrivingModel(const EcoDrivingParams& params);

  int num_states() const override { return 2; }
  int num_inputs() const override { return 1; }
  std::vector<std::string> signal_names() const override;
  void Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const override;

  // m + Theta_w / r_w^2 + Theta_m gamma^2 / r_w^2 (kg).
  double effective_mass() const { return effective_mass_; }
  // The force the motor can give at the wheels at low speed (N).
  double max_force() const;
  // F_res at speed v on grade alpha (N).
  double Resistance(double v, double alpha) const;

 private:
  models::VehicleParams vehicle_;
  double gamma_, eta_;
  models::ElectricMachine motor_;
  models::Battery battery_;
  double ocv_, r_dis_, r_chg_;
  double auxiliary_power_;
  double time_price_;  // J per s
  double effective_mass_;
};

}  // namespace dpem::problems::detail
