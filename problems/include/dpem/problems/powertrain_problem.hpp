// A ready-made optimal control problem for a powertrain: its parameters, how it becomes a
// dp::Problem on a driving cycle, and how its trajectories turn into fuel and energy figures.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dpem/base/parameter_set.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/trajectory.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/engine_efficiency_map.hpp"

namespace dpem::problems {

// Grid sizes; 0 takes the problem's default.
struct GridSettings {
  int state_points = 0;  // points of the main state (SOC, tank pressure)
  int input_points = 0;  // points of the main continuous input (torque split, power, setting)
};

// What a summary needs to know to turn a trajectory into fuel and energy figures.
struct EnergyAccounting {
  double fuel_lower_heating_value = 42.6e6;  // J/kg
  double fuel_density = 0.745;               // kg/l
  int soc_state = -1;                        // index of the SOC among the states; -1: no battery
  // Chemical energy per unit SOC (J): Q_0 U_oc at the target SOC. The SOC-corrected fuel adds
  // (SOC_0 - SOC_N) times this, divided by the correction efficiency and the heating value.
  double battery_energy_per_soc = 0.0;
  // Efficiency with which fuel energy becomes stored electric energy in this powertrain (stated
  // in the summary next to the corrected fuel).
  double soc_correction_efficiency = 0.3;
  // The fuel is a liquid whose volume reports give (l/100 km); false (hydrogen): mass per
  // distance (kg/100 km) instead.
  bool liquid_fuel = true;
  // The energy store among the states when it is not a battery's SOC (the flywheel's speed, the
  // supercapacitor's voltage); -1: the SOC, if any. A comparison values the store's final
  // deviation at DP's marginal value.
  int storage_state = -1;
  // What the DP minimizes when it is not a fuel: its name and unit for reports, and the size of
  // that unit in the cost's own (1e3: a cost in J reported in kJ). Empty name: the fuel above.
  std::string cost_name;
  std::string cost_unit;
  double cost_unit_size = 1.0;

  bool has_fuel() const { return cost_name.empty(); }
  // storage_state, else soc_state: -1 without an energy store.
  int StoreState() const { return storage_state >= 0 ? storage_state : soc_state; }
};

// A figure of merit of one problem that the common summary does not carry (hydrogen per
// distance, a battery's RMS current), for the reports and summary.json.
struct Figure {
  std::string name;  // snake_case with its unit: "hydrogen_kg_per_100km"
  double value = 0.0;
};

class PowertrainProblem {
 public:
  virtual ~PowertrainProblem() = default;

  // The name on the command line ("parallel") and a one-line description.
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;

  // The parameters, bound to this object (valid while it lives): load TOML into them, write them.
  virtual base::ParameterSet Parameters() = 0;
  // Parameters() and the keys every problem's file has: the top-level `cycle`.
  base::ParameterSet Config();
  void LoadConfig(const std::filesystem::path& toml) { Config().LoadFile(toml); }
  std::string ConfigToml() { return Config().ToToml(); }
  // The cycle the configuration names (`cycle = "udds"`, a file relative to the TOML file made
  // absolute), for runs that name none themselves; "" when it names none.
  const std::string& cycle() const { return cycle_; }
  // The cycle a run uses: `requested` when not empty, else cycle(), else "nedc".
  std::string CycleFor(const std::string& requested) const;

  // The DP problem on a cycle. Throws ConfigError or models::DataError when the parameters or
  // the maps they name are inconsistent, naming what is wrong.
  virtual dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const = 0;

  virtual EnergyAccounting Accounting() const = 0;

  // Solver options this problem is best solved with (a user's flags override them).
  virtual dp::Options DefaultOptions() const { return {}; }

  // The engine's efficiency map with its full-load curve, for the comparison's plots; empty for
  // a problem without an engine (the default). Throws as Build does for inconsistent parameters.
  virtual EngineEfficiencyMap EngineMap() const { return {}; }

  // What the problem offers controllers beyond its states and signals (problems/traits.hpp): the
  // architecture a rule-based strategy is written for ("parallel_drivetrain", "genset").
  virtual std::vector<std::string> Traits() const { return {}; }

  // The problem's own figures of a trajectory of its dp::Problem on `cycle`; none by default.
  virtual std::vector<Figure> Figures(const models::Cycle& /*cycle*/,
                                      const dp::Problem& /*dp_problem*/,
                                      const dp::Trajectory& /*trajectory*/) const {
    return {};
  }

 private:
  std::string cycle_;
};

// The registered problems: conventional, parallel, series, power-split, pneumatic, fuel-cell,
// supercap-ev, flywheel, eco-driving.
std::vector<std::string> ProblemNames();
// A problem with its built-in reference parameters; throws ConfigError listing the names.
std::unique_ptr<PowertrainProblem> MakeProblem(const std::string& name);

}  // namespace dpem::problems
