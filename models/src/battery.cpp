#include "dpem/models/battery.hpp"

#include <utility>
#include <vector>

#include "detail/array_eval.hpp"
#include "detail/internal_resistance.hpp"
#include "detail/range_check.hpp"
#include "dpem/models/data_error.hpp"

namespace dpem::models {

namespace {

void CheckCurve(const Curve& curve, bool strictly_positive, const std::string& field,
                const std::string& unit) {
  detail::Require(!curve.empty(), field, "the curve is empty");
  for (std::size_t i = 0; i < curve.y().size(); ++i) {
    const double y = curve.y()[i];
    const bool ok = strictly_positive ? y > 0.0 : y >= 0.0;
    detail::Require(ok, field,
                    "the value at SOC " + detail::FormatNumber(curve.x()[i]) + " is " +
                        detail::FormatNumber(y) + " " + unit + "; allowed range " +
                        (strictly_positive ? "(0, inf)" : "[0, inf)"));
  }
}

Curve Scaled(const Curve& curve, double factor) {
  std::vector<double> y = curve.y();
  for (double& v : y) v *= factor;
  return Curve(curve.x(), std::move(y));
}

// The kernel behind both Current overloads: the arguments are array expressions of one size.
template <typename Ocv, typename Rdis, typename Rchg>
void SolveCurrent(const BatteryParameters& p, const Ocv& ocv, const Rdis& r_dis, const Rchg& r_chg,
                  const ConstArrayRef& power, ArrayRef current, MaskRef feasible) {
  // Discharge resistance when delivering power, charge resistance when absorbing it.
  const auto r = (power > 0.0).select(r_dis, r_chg);
  detail::SolveInternalResistance(ocv, r, power, current, feasible);
  feasible = feasible && current <= p.max_discharge_current && current >= -p.max_charge_current;
}

}  // namespace

void BatteryParameters::Validate() const {
  CheckCurve(open_circuit_voltage, true, "BatteryParameters.open_circuit_voltage", "V");
  CheckCurve(discharge_resistance, false, "BatteryParameters.discharge_resistance", "ohm");
  CheckCurve(charge_resistance, false, "BatteryParameters.charge_resistance", "ohm");
  detail::CheckPositive(capacity, "BatteryParameters.capacity", "A s");
  detail::CheckEfficiency(coulombic_efficiency, "BatteryParameters.coulombic_efficiency");
  detail::CheckPositiveLimit(max_discharge_current, "BatteryParameters.max_discharge_current", "A");
  detail::CheckPositiveLimit(max_charge_current, "BatteryParameters.max_charge_current", "A");
  detail::CheckRange(min_soc, 0.0, false, 1.0, true, "BatteryParameters.min_soc", "-");
  detail::CheckRange(max_soc, min_soc, true, 1.0, false, "BatteryParameters.max_soc", "-");
}

BatteryParameters SeriesParallelPack(const BatteryParameters& module, int in_series,
                                     int in_parallel) {
  detail::CheckRange(in_series, 1.0, false, kInfinity, true, "SeriesParallelPack in_series", "-");
  detail::CheckRange(in_parallel, 1.0, false, kInfinity, true, "SeriesParallelPack in_parallel",
                     "-");
  const double ns = in_series, np = in_parallel;
  BatteryParameters pack = module;
  pack.open_circuit_voltage = Scaled(module.open_circuit_voltage, ns);
  pack.discharge_resistance = Scaled(module.discharge_resistance, ns / np);
  pack.charge_resistance = Scaled(module.charge_resistance, ns / np);
  pack.capacity = module.capacity * np;
  pack.max_discharge_current = module.max_discharge_current * np;
  pack.max_charge_current = module.max_charge_current * np;
  return pack;
}

Battery::Battery(BatteryParameters parameters) : parameters_(std::move(parameters)) {
  parameters_.Validate();
}

void Battery::EvaluateSoc(const ConstArrayRef& soc, BatterySocTerms* terms) const {
  const Eigen::Index n = soc.size();
  terms->open_circuit_voltage.resize(n);
  terms->discharge_resistance.resize(n);
  terms->charge_resistance.resize(n);
  detail::EvaluateCurve(parameters_.open_circuit_voltage, soc, terms->open_circuit_voltage);
  detail::EvaluateCurve(parameters_.discharge_resistance, soc, terms->discharge_resistance);
  detail::EvaluateCurve(parameters_.charge_resistance, soc, terms->charge_resistance);
}

BatterySocTerms Battery::EvaluateSoc(const ConstArrayRef& soc) const {
  BatterySocTerms terms;
  EvaluateSoc(soc, &terms);
  return terms;
}

void Battery::Current(const ConstArrayRef& open_circuit_voltage,
                      const ConstArrayRef& discharge_resistance,
                      const ConstArrayRef& charge_resistance, const ConstArrayRef& power,
                      ArrayRef current, MaskRef feasible) const {
  const Eigen::Index n = power.size();
  detail::RequireSameSize(n, open_circuit_voltage.size(), "Battery::Current open_circuit_voltage");
  detail::RequireSameSize(n, discharge_resistance.size(), "Battery::Current discharge_resistance");
  detail::RequireSameSize(n, charge_resistance.size(), "Battery::Current charge_resistance");
  detail::RequireSameSize(n, current.size(), "Battery::Current current");
  detail::RequireSameSize(n, feasible.size(), "Battery::Current feasible");
  SolveCurrent(parameters_, open_circuit_voltage, discharge_resistance, charge_resistance, power,
               current, feasible);
}

void Battery::Current(double open_circuit_voltage, double discharge_resistance,
                      double charge_resistance, const ConstArrayRef& power, ArrayRef current,
                      MaskRef feasible) const {
  const Eigen::Index n = power.size();
  detail::RequireSameSize(n, current.size(), "Battery::Current current");
  detail::RequireSameSize(n, feasible.size(), "Battery::Current feasible");
  SolveCurrent(parameters_, Array::Constant(n, open_circuit_voltage),
               Array::Constant(n, discharge_resistance), Array::Constant(n, charge_resistance),
               power, current, feasible);
}

void Battery::Resistance(const ConstArrayRef& discharge_resistance,
                         const ConstArrayRef& charge_resistance, const ConstArrayRef& power,
                         ArrayRef resistance) {
  resistance = (power > 0.0).select(discharge_resistance, charge_resistance);
}

void Battery::SocRate(const ConstArrayRef& current, ArrayRef soc_rate) const {
  const double eta = parameters_.coulombic_efficiency;
  // A multiplication, not a division, per pair: see detail/internal_resistance.hpp.
  soc_rate = (current < 0.0).select(eta * current, current) * (-1.0 / parameters_.capacity);
}

void Battery::NextSoc(const ConstArrayRef& soc, const ConstArrayRef& current, double h,
                      ArrayRef next_soc) const {
  const double eta = parameters_.coulombic_efficiency;
  next_soc = soc - (h / parameters_.capacity) * (current < 0.0).select(eta * current, current);
}

void Battery::WithinSocWindow(const ConstArrayRef& soc, MaskRef within) const {
  within = soc >= parameters_.min_soc && soc <= parameters_.max_soc;
}

void Battery::TerminalVoltage(const ConstArrayRef& open_circuit_voltage,
                              const ConstArrayRef& resistance, const ConstArrayRef& current,
                              ArrayRef voltage) {
  voltage = open_circuit_voltage - resistance * current;
}

void Battery::InternalLosses(const ConstArrayRef& resistance, const ConstArrayRef& current,
                             ArrayRef losses) {
  losses = resistance * current.square();
}

void Battery::ChemicalPower(const ConstArrayRef& open_circuit_voltage, const ConstArrayRef& current,
                            ArrayRef power) {
  power = open_circuit_voltage * current;
}

Battery::Step Battery::Evaluate(const ConstArrayRef& soc, const ConstArrayRef& power,
                                double h) const {
  detail::RequireSameSize(soc.size(), power.size(), "Battery::Evaluate power");
  const BatterySocTerms terms = EvaluateSoc(soc);
  Step step;
  const Eigen::Index n = soc.size();
  step.current.resize(n);
  step.resistance.resize(n);
  step.next_soc.resize(n);
  step.feasible.resize(n);
  Current(terms.open_circuit_voltage, terms.discharge_resistance, terms.charge_resistance, power,
          step.current, step.feasible);
  Resistance(terms.discharge_resistance, terms.charge_resistance, power, step.resistance);
  NextSoc(soc, step.current, h, step.next_soc);
  step.feasible =
      step.feasible && step.next_soc >= parameters_.min_soc && step.next_soc <= parameters_.max_soc;
  return step;
}

}  // namespace dpem::models
