// The battery electric vehicle with a supercapacitor (Guzzella & Sciarretta ch. 4.5-4.6): the
// battery sits on the DC bus; a supercapacitor module joins it through a bidirectional DC/DC
// converter and shaves the battery's current peaks, taking the braking energy and giving it back
// for the next acceleration. The motor drives the wheels through a fixed reduction.
//
//   traction   wheels, reduction, motor and friction brakes per stage
//   (detail/electric_traction.hpp) DC/DC      input P_dc, the power it delivers to the bus (> 0
//   from the supercapacitor);
//              models::PowerLink: P_sc = P_dc / eta_f (P_dc >= 0), P_dc eta_b (< 0); |P_dc| <= max
//   supercap   P_sc = U I - R I^2 at its terminals, U_k+1 = U_k - h I / C (models::Supercapacitor)
//   battery    P_b = P_m + P_aux - P_dc (internal-resistance battery, constant U_oc and R; its SOC
//              moves by under 2 % on a test cycle and is not a state)
//
// State: the supercapacitor's voltage U, from U_0 into the final box [U_0, U_max] (no energy
// borrowed from it). Cost (control.cost): the battery's ohmic losses R I_b^2 h (J), proportional
// to the integral of I_b^2 and so to the square of the RMS current, the usual ageing proxy; or
// the battery's chemical energy U_oc I_b h (J), the energy the trip takes from it.
#pragma once

#include <string>

#include "dpem/models/cycle.hpp"
#include "dpem/models/power_link.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/problems/supercapacitor_config.hpp"

namespace dpem::problems {

// The reference vehicle, a 2011 Nissan Leaf with a 48-cell supercapacitor module (sources in
// supercap_ev.cpp and problems/README.md).
VehicleConfig LeafVehicle();
MachineConfig LeafMotor();
BatteryConfig LeafBattery();
SupercapacitorConfig LeafSupercapacitor();

struct SupercapEvParams {
  VehicleConfig vehicle = LeafVehicle();
  double reduction_ratio = 7.94;       // motor speed / wheel speed
  double reduction_efficiency = 0.97;  // both directions
  MachineConfig motor = LeafMotor();
  BatteryConfig battery = LeafBattery();
  SupercapacitorConfig supercap = LeafSupercapacitor();
  models::PowerLinkParameters dcdc = {0.95, 0.95, 60e3};
  double initial_voltage = 120.0;       // V, also the final box's lower end
  std::string cost = "battery_losses";  // or "battery_energy"
  bool regenerative_braking = true;
  int state_points = 201;          // default voltage grid points
  int input_points = 41;           // default DC/DC power points, -max .. max
  double auxiliary_power = 300.0;  // W from the bus
  double step = 1.0;               // s, the cycle is resampled to it when it differs
};

// Battery figures of a trajectory of this problem: its RMS and peak current, its losses and the
// chemical energy it gave.
struct BatteryStress {
  double rms_current = 0.0;   // A
  double peak_current = 0.0;  // A, the largest |I_b|
  double losses_kj = 0.0;     // sum R I_b^2 h
  double energy_kj = 0.0;     // sum U_oc I_b h
  // False when the run did not complete (the battery alone exceeds its current limit); the
  // figures are then NaN and `message` says where.
  bool completed = true;
  std::string message;
};

class SupercapEvProblem final : public PowertrainProblem {
 public:
  SupercapEvProblem() = default;
  explicit SupercapEvProblem(SupercapEvParams params) : params_(std::move(params)) {}

  std::string name() const override { return "supercap-ev"; }
  std::string description() const override {
    return "battery EV with a supercapacitor (Nissan Leaf 2011): supercapacitor voltage state, "
           "DC/DC power input, battery losses or energy cost";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  dp::Options DefaultOptions() const override;
  // The battery's figures with the supercapacitor and alone (BatteryStress), losses_saved_pct,
  // and supercap_stored_gain_kj, 1/2 C (U_N^2 - U_0^2).
  std::vector<Figure> Figures(const models::Cycle& cycle, const dp::Problem& dp_problem,
                              const dp::Trajectory& trajectory) const override;

  // From the signals of a trajectory of this problem's model.
  static BatteryStress Stress(const dp::Trajectory& trajectory, double h);
  // The battery alone (the DC/DC off, P_dc = 0 at every stage), through the same model and
  // forward simulation.
  BatteryStress BatteryAlone(const models::Cycle& cycle) const;

  SupercapEvParams& params() { return params_; }
  const SupercapEvParams& params() const { return params_; }

 private:
  SupercapEvParams params_;
};

}  // namespace dpem::problems
