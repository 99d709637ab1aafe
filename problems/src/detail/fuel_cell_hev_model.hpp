// The fuel-cell HEV as a dp::Model (see fuel_cell_hev.hpp for the equations). The traction side
// depends on the stage only and is evaluated for all stages at construction; the fuel cell and
// the DC/DC depend on the input only; the battery joins them per (state, input) pair, with the
// SOC problems' shared stage-value layout and fast paths (soc_pairs.hpp).
#pragma once

#include <string>
#include <vector>

#include "detail/electric_traction.hpp"
#include "detail/soc_shift_model.hpp"
#include "dpem/dp/model.hpp"
#include "dpem/models/battery.hpp"
#include "dpem/models/fuel_cell.hpp"
#include "dpem/problems/fuel_cell_hev.hpp"

namespace dpem::problems::detail {

ElectricDrive FuelCellHevDrive(const FuelCellHevParams& params);

// The fuel cell and its DC/DC at a set of net-power inputs.
struct FuelCellOperation {
  models::Array current, hydrogen_rate, on, bus_power;
  models::Mask feasible;
  void Resize(Eigen::Index n);
};

// Off at P = 0; on within [min_power, max]; the hydrogen of the stack current of P.
void EvaluateFuelCell(const models::FuelCellSystem& system, double min_power,
                      double dcdc_efficiency, const double* net_power, Eigen::Index n,
                      FuelCellOperation& op);

class FuelCellHevModel final : public SocShiftModel {
 public:
  FuelCellHevModel(const FuelCellHevParams& params, ElectricTraction traction);

  int num_states() const override { return 1; }
  int num_inputs() const override { return 1; }
  std::vector<std::string> signal_names() const override;
  int num_stage_values() const override { return 4; }
  void PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                    double* stage_values) const override;
  // A SOC-dependent battery's OCV and resistances, once per stage and state.
  int num_node_values() const override;
  // The SOC is read once per group (EvaluateSocPairs).
  bool reads_pair_states() const override { return false; }
  void PrepareNodes(const dp::Stage& stage, const dp::StateSet& states,
                    double* node_values) const override;
  void Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const override;

  const ElectricTraction& traction() const { return traction_; }
  const models::FuelCellSystem& fuel_cell() const { return fuel_cell_; }

 private:
  bool SocShiftHolds() const override { return constant_battery_; }
  void EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const;

  ElectricTraction traction_;
  models::FuelCellSystem fuel_cell_;
  double min_power_;
  double dcdc_efficiency_;
  models::Battery battery_;
  double auxiliary_power_;
  bool constant_battery_;
  double ocv_, r_dis_, r_chg_;  // of a constant battery
};

}  // namespace dpem::problems::detail
