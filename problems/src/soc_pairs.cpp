#include "detail/soc_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "detail/soc_group.hpp"
#include "detail/thread_scratch.hpp"

namespace dpem::problems::detail {

namespace {

// Per thread, sized on first use and reused stage after stage (no allocation in the loop).
struct SocScratch {
  models::Array power, current, soc_rate;
  models::Mask feasible;
  std::vector<uint8_t> bytes;
  void Resize(Eigen::Index n) {
    ResizeEach(n, power, current, soc_rate, feasible);
    GrowEach(n, bytes);
  }
};

}  // namespace

void WriteSocStageValues(const models::Battery& battery, bool constant_battery, double ocv,
                         double r_dis, double r_chg, double h, const models::Array& battery_power,
                         const models::Mask& feasible, const models::Array& fuel_rate,
                         const models::Array& on, double* stage_values) {
  const Eigen::Index n = battery_power.size();
  using Map = Eigen::Map<models::Array>;
  Map first(stage_values + kSocChangeOrPower * n, n), fuel(stage_values + kFuel * n, n);
  Map ok(stage_values + kFeasible * n, n), engine_on(stage_values + kEngineOn * n, n);
  if (constant_battery) {
    SocScratch& s = ThreadLocal<SocScratch>();
    s.Resize(n);
    battery.Current(ocv, r_dis, r_chg, battery_power, s.current, s.feasible);
    battery.SocRate(s.current, s.soc_rate);
    first = h * s.soc_rate;
    ok = (feasible && s.feasible).cast<double>();
  } else {
    first = battery_power;
    ok = feasible.cast<double>();
  }
  fuel = fuel_rate * h;
  engine_on = on;
}

void PrepareSocNodes(const models::Battery& battery, const dp::StateSet& states,
                     double* node_values) {
  const models::BatteryParameters& b = battery.parameters();
  const int64_t n = states.size;
  const double* soc = states.x[0];
  for (int64_t s = 0; s < n; ++s) {
    node_values[kOcv * n + s] = b.open_circuit_voltage(soc[s]);
    node_values[kDischargeResistance * n + s] = b.discharge_resistance(soc[s]);
    node_values[kChargeResistance * n + s] = b.charge_resistance(soc[s]);
  }
}

bool IsConstantBattery(const models::Battery& battery) {
  const models::BatteryParameters& b = battery.parameters();
  return b.open_circuit_voltage.x().size() == 1 && b.discharge_resistance.x().size() == 1 &&
         b.charge_resistance.x().size() == 1;
}

void EvaluateBatteryPairs(const models::Battery& battery, bool constant_battery, double ocv,
                          double r_dis, double r_chg, const dp::Stage& stage,
                          const dp::PairSet& pairs, const models::Array& power, BatteryPairs* out) {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  ResizeEach(n, out->ocv, out->r_dis, out->r_chg, out->current, out->soc_rate, out->resistance,
             out->feasible);
  const Eigen::Map<const models::Array> soc(pairs.x[0], n);
  const models::BatteryParameters& b = battery.parameters();
  for (Eigen::Index p = 0; p < n; ++p) {
    out->ocv(p) = constant_battery ? ocv : b.open_circuit_voltage(soc(p));
    out->r_dis(p) = constant_battery ? r_dis : b.discharge_resistance(soc(p));
    out->r_chg(p) = constant_battery ? r_chg : b.charge_resistance(soc(p));
  }
  battery.Current(out->ocv, out->r_dis, out->r_chg, power, out->current, out->feasible);
  battery.SocRate(out->current, out->soc_rate);
  models::Battery::Resistance(out->r_dis, out->r_chg, power, out->resistance);
  double* soc_next = pairs.x_next[0];
  for (Eigen::Index p = 0; p < n; ++p) soc_next[p] = soc(p) + stage.h * out->soc_rate(p);
}

void EvaluateSocPairs(const models::Battery& battery, bool constant_battery, const dp::Stage& stage,
                      const dp::PairSet& pairs) {
  const int64_t stride = pairs.stage_values_stride;
  const double* first = pairs.stage_values + kSocChangeOrPower * stride;
  const double* fuel = pairs.stage_values + kFuel * stride;
  const double* feasible = pairs.stage_values + kFeasible * stride;
  const int32_t* index = pairs.input_index;
  // The SOC is read per group (Model::reads_pair_states): pairs.x may be null.
  double* soc_next = pairs.x_next[0];
  if (constant_battery && pairs.num_set_inputs == stride) {
    // Groups run through the combinations in order: contiguous loops the compiler vectorizes,
    // and the feasibility converted to bytes once for all groups.
    SocScratch& scratch = ThreadLocal<SocScratch>();
    scratch.Resize(static_cast<Eigen::Index>(stride));
    uint8_t* ok_bytes = scratch.bytes.data();
    for (int64_t j = 0; j < stride; ++j) ok_bytes[j] = feasible[j] != 0.0;
    for (int64_t g = 0; g < pairs.num_set_states; ++g) {
      const int64_t base = g * stride;
      double* __restrict next = soc_next + base;
      const double x = pairs.group_state(0, g);
      for (int64_t j = 0; j < stride; ++j) next[j] = x + first[j];
      std::copy_n(fuel, stride, pairs.cost + base);
      std::copy_n(ok_bytes, stride, pairs.feasible + base);
    }
  } else if (constant_battery) {
    for (int64_t p = 0; p < pairs.size; ++p) {
      const int32_t i = index[p];
      soc_next[p] = pairs.group_state(0, p / pairs.num_set_inputs) + first[i];
      pairs.cost[p] = fuel[i];
      pairs.feasible[p] = feasible[i] != 0.0;
    }
  } else {
    // The OCV and resistances depend on the SOC: once per state group (the node values), then
    // the current over the group's inputs.
    SocScratch& s = ThreadLocal<SocScratch>();
    const int64_t group = pairs.num_set_inputs;
    s.Resize(static_cast<Eigen::Index>(group));
    const models::BatteryParameters& b = battery.parameters();
    auto terms = [&](int64_t g, double x, double* ocv, double* r_dis, double* r_chg) {
      if (pairs.node_values != nullptr) {
        *ocv = pairs.node_value(kOcv, g);
        *r_dis = pairs.node_value(kDischargeResistance, g);
        *r_chg = pairs.node_value(kChargeResistance, g);
      } else {
        *ocv = b.open_circuit_voltage(x);
        *r_dis = b.discharge_resistance(x);
        *r_chg = b.charge_resistance(x);
      }
    };
    if (group == stride) {
      // Groups run through the combinations in order: the powers, fuel and feasibility are read
      // contiguously, the latter converted to bytes once for all groups.
      uint8_t* ok_bytes = s.bytes.data();
      for (int64_t j = 0; j < stride; ++j) ok_bytes[j] = feasible[j] != 0.0;
      for (int64_t g = 0; g < pairs.num_set_states; ++g) {
        const int64_t base = g * group;
        double ocv, r_dis, r_chg;
        const double x = pairs.group_state(0, g);
        terms(g, x, &ocv, &r_dis, &r_chg);
        SocGroup(b, stage.h, x, ocv, r_dis, r_chg, first, fuel, ok_bytes, group, soc_next + base,
                 pairs.cost + base, pairs.feasible + base);
      }
      return;
    }
    for (int64_t g = 0; g < pairs.num_set_states; ++g) {
      const int64_t base = g * group;
      const double x = pairs.group_state(0, g);
      for (int64_t j = 0; j < group; ++j) s.power(j) = first[index[base + j]];
      double ocv, r_dis, r_chg;
      terms(g, x, &ocv, &r_dis, &r_chg);
      battery.Current(ocv, r_dis, r_chg, s.power, s.current, s.feasible);
      battery.SocRate(s.current, s.soc_rate);
      for (int64_t j = 0; j < group; ++j) {
        const int64_t p = base + j;
        const int32_t i = index[p];
        soc_next[p] = x + stage.h * s.soc_rate(j);
        pairs.cost[p] = fuel[i];
        pairs.feasible[p] = feasible[i] != 0.0 && s.feasible(j);
      }
    }
  }
}

namespace {

// The start cost of turning the engine on (now_on) from was_on: one definition for the pairs and
// the shifts, so that both add the same bits.
inline double StartCost(double start_fuel, double now_on, double was_on) {
  return start_fuel * now_on * (1.0 - was_on);
}

}  // namespace

void AddEngineStarts(const dp::PairSet& pairs, int engine_index, double start_fuel) {
  const double* on = pairs.stage_values + kEngineOn * pairs.stage_values_stride;
  const double* was_on = pairs.x[engine_index];
  double* next = pairs.x_next[engine_index];
  for (int64_t p = 0; p < pairs.size; ++p) {
    const double now_on = on[pairs.input_index[p]];
    next[p] = now_on;
    pairs.cost[p] += StartCost(start_fuel, now_on, was_on[p]);
  }
}

void SocEngineShift(const dp::InputSet& inputs, const double* stage_values, const double* labels,
                    double start_fuel, double* const* next, double* cost, uint8_t* feasible) {
  SocStateIncrement(inputs, stage_values, next[0], cost, feasible);
  const int64_t n = inputs.size;
  const double* on = stage_values + kEngineOn * n;
  for (int64_t i = 0; i < n; ++i) {
    next[1][i] = on[i];
    cost[i] += StartCost(start_fuel, on[i], labels[1]);
  }
}

void InverseSocShift(const dp::InputSet& inputs, const double* stage_values, const double* x_next,
                     double* const* x) {
  const int64_t n = inputs.size;
  for (int64_t i = 0; i < n; ++i) {
    x[0][i] = stage_values[kFeasible * n + i] != 0.0
                  ? x_next[0] - stage_values[kSocChangeOrPower * n + i]
                  : std::nan("");
  }
}

void SocStateIncrement(const dp::InputSet& inputs, const double* stage_values, double* increment,
                       double* cost, uint8_t* feasible) {
  const int64_t n = inputs.size;
  for (int64_t i = 0; i < n; ++i) {
    increment[i] = stage_values[kSocChangeOrPower * n + i];
    cost[i] = stage_values[kFuel * n + i];
    feasible[i] = stage_values[kFeasible * n + i] != 0.0;
  }
}

EnergyAccounting SocAccounting(const models::WillansEngineParams& fuel,
                               const BatteryConfig& battery, const SocConfig& soc,
                               double soc_correction_efficiency) {
  return SocAccounting(fuel.lower_heating_value, fuel.fuel_density, battery, soc,
                       soc_correction_efficiency);
}

EnergyAccounting SocAccounting(double lower_heating_value, double density,
                               const BatteryConfig& battery, const SocConfig& soc,
                               double soc_correction_efficiency) {
  EnergyAccounting a;
  const models::Battery b = battery.Make();
  a.fuel_lower_heating_value = lower_heating_value;
  a.fuel_density = density / 1000.0;
  a.soc_state = 0;
  const double target = 0.5 * (soc.final_min + soc.final_max);
  a.battery_energy_per_soc = b.parameters().capacity * b.parameters().open_circuit_voltage(target);
  a.soc_correction_efficiency = soc_correction_efficiency;
  return a;
}

}  // namespace dpem::problems::detail
