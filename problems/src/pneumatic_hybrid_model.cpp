#include "detail/pneumatic_hybrid_model.hpp"

#include <algorithm>
#include <cmath>

#include "detail/thread_scratch.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using models::PneumaticMode;
using ConstMap = Eigen::Map<const Array>;
using Map = Eigen::Map<Array>;

constexpr double kConventional = static_cast<double>(PneumaticMode::kConventional);
constexpr double kSupercharged = static_cast<double>(PneumaticMode::kSupercharged);
constexpr double kMotor = static_cast<double>(PneumaticMode::kPneumaticMotor);
constexpr double kPump = static_cast<double>(PneumaticMode::kPneumaticPump);
constexpr double kNoMode = -1.0;

// Scratch per thread, reused stage after stage. The operation is sized by the input set (the
// same at every stage); the per-pair arrays only grow, as blocks of pairs differ in size, and
// are used through head(n), so that nothing allocates once the largest block was seen.
struct Scratch {
  PneumaticOperation op;
  Array mode, speed, torque, scale, fuel, air, air_total;
  Mask ok;
  std::vector<uint8_t> feasible;
  void Reserve(Eigen::Index n) {
    GrowEach(n, mode, speed, torque, scale, fuel, air, air_total, ok, feasible);
  }
};

}  // namespace

void PneumaticOperation::Resize(Eigen::Index n) {
  ResizeEach(n, mode, setting, engine_speed, engine_torque, fuel_rate, eval_mode, eval_torque,
             air_scale, friction_brake_power, gearbox_loss, clutch_loss, inertia_power, engine_on,
             feasible);
}

PneumaticHybridModel::PneumaticHybridModel(const PneumaticHybridParams& params, StageDemand demand)
    : params_(params),
      demand_(std::move(demand)),
      engine_(params.engine.params, params.tank.params),
      pneumatic_(params.modes != "conventional") {
  const models::PneumaticEngineParams& e = params.engine.params;
  const models::AirTankParams& t = params.tank.params;
  const models::Gearbox gearbox(params.gearbox.params);
  const double eta = gearbox.params().efficiency;
  const double r_w = params.vehicle.params.wheel_radius;
  const double idle = e.idle_speed;
  // Idling declutched burns the Willans line's fuel at zero torque: the friction power
  // T_0 w_idle over e H_l (models::Engine::IdleFuelRate of the same engine).
  idle_fuel_rate_ =
      engine_.FrictionTorque() * idle / (e.willans_efficiency * e.lower_heating_value);
  gas_rt_ = t.gas_constant * t.temperature;
  pressure_per_mass_ = gas_rt_ / t.volume;  // m = p V / (R T)

  const int n = static_cast<int>(demand_.vehicle_speed.size());
  stages_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    PneumaticStage& st = stages_[static_cast<std::size_t>(k)];
    const bool standstill = demand_.standstill(k);
    const double w_w = demand_.wheel_speed(k), t_w = demand_.wheel_torque(k);
    st.gear = demand_.gear.size() > 0 ? demand_.gear(k) : 0;
    st.start = params.stop_at_standstill && !standstill && k > 0 && demand_.standstill(k - 1);
    if (standstill) {
      st.kind = params.stop_at_standstill ? PneumaticStage::kOff : PneumaticStage::kIdle;
      st.engine_speed = params.stop_at_standstill ? 0.0 : idle;
      continue;
    }
    if (st.gear == 0) {
      st.kind = t_w > 0.0 ? PneumaticStage::kImpossible : PneumaticStage::kIdle;
      st.engine_speed = idle;
      continue;
    }
    st.ratio = gearbox.OverallRatio(st.gear);
    st.gearbox_speed = st.ratio * w_w;
    st.gearbox_torque = t_w > 0.0 ? t_w / (st.ratio * eta) : t_w * eta / st.ratio;
    if (st.gearbox_speed < idle) {
      // Clutch (book 3.2.4): slips at the idle speed when driving, opens when braking.
      st.engine_speed = idle;
      if (st.gearbox_torque > 0.0) {
        st.kind = PneumaticStage::kTraction;
        st.demand = st.gearbox_torque;
      } else {
        st.kind = PneumaticStage::kIdle;
      }
      continue;
    }
    st.engine_speed = st.gearbox_speed;
    st.inertia_torque = e.inertia * st.ratio * demand_.acceleration(k) / r_w;
    st.demand = st.gearbox_torque + st.inertia_torque;
    st.kind = st.demand > 0.0 ? PneumaticStage::kTraction : PneumaticStage::kBraking;
  }
  // The conventional and supercharged fuel at each stage's demand: neither depends on the tank
  // pressure (the tank only limits the supercharged torque, checked per pair).
  Array speed(n), torque(n), pressure(n), conventional(n), supercharged(n), air(n);
  Mask conventional_ok(n), supercharged_ok(n);
  for (int k = 0; k < n; ++k) {
    speed(k) = stages_[static_cast<std::size_t>(k)].engine_speed;
    torque(k) = stages_[static_cast<std::size_t>(k)].demand;
  }
  pressure.setConstant(t.max_pressure);
  engine_.Evaluate(PneumaticMode::kConventional, speed, torque, pressure, conventional, air,
                   conventional_ok);
  engine_.Evaluate(PneumaticMode::kSupercharged, speed, torque, pressure, supercharged, air,
                   supercharged_ok);
  for (int k = 0; k < n; ++k) {
    PneumaticStage& st = stages_[static_cast<std::size_t>(k)];
    st.conventional_fuel = conventional(k);
    st.conventional_ok = conventional_ok(k);
    st.supercharged_fuel = supercharged(k);
  }
}

std::vector<std::string> PneumaticHybridModel::signal_names() const {
  namespace s = signals;
  return {s::kVehicleSpeed, s::kWheelPower,  s::kWheelTorque, s::kGear,        s::kEngineSpeed,
          s::kEngineTorque, s::kEnginePower, s::kEngineOn,    s::kEngineStart, s::kFuelRate,
          s::kMode,         "mode_setting",  "air_flow",      "air_power",     s::kBrakePower,
          "gearbox_loss",   "clutch_loss",   "inertia_power"};
}

void PneumaticHybridModel::Operate(int k, const double* mode, const double* setting, Eigen::Index n,
                                   PneumaticOperation& op) const {
  op.Resize(n);
  const PneumaticStage& st = stages_[static_cast<std::size_t>(k)];
  const double w_w = demand_.standstill(k) ? 0.0 : demand_.wheel_speed(k);
  const double t_w = demand_.standstill(k) ? 0.0 : demand_.wheel_torque(k);
  const double eta = params_.gearbox.params.efficiency;
  const double friction = engine_.FrictionTorque();

  for (Eigen::Index i = 0; i < n; ++i) {
    const double m = mode[i], s = setting[i];
    op.mode(i) = m;
    op.setting(i) = s;
    bool ok =
        s >= 0.0 && s <= 1.0 &&
        (m == kConventional || (pneumatic_ && (m == kSupercharged || m == kMotor || m == kPump)));
    double torque = 0.0, fuel = 0.0, eval = kNoMode, eval_torque = 0.0, scale = 0.0;
    double brake = 0.0, gearbox_loss = 0.0, clutch_loss = 0.0, inertia = 0.0;
    switch (st.kind) {
      case PneumaticStage::kOff:
        break;  // every mode alike: the engine is stopped
      case PneumaticStage::kImpossible:
        ok = false;
        break;
      case PneumaticStage::kIdle:
        brake = std::max(0.0, -t_w) * w_w;
        if (m == kConventional) {
          fuel = idle_fuel_rate_;
        } else if (m == kMotor) {
          fuel = (1.0 - s) * idle_fuel_rate_;
          if (s > 0.0) {
            eval = kMotor;
            scale = s;
          }
        } else {
          ok = false;
        }
        break;
      case PneumaticStage::kTraction:
        torque = st.demand;
        if (m == kConventional) {
          fuel = st.conventional_fuel;
          ok = ok && st.conventional_ok;
        } else if (m == kSupercharged) {
          fuel = st.supercharged_fuel;
          eval = kSupercharged;
          scale = 1.0;
        } else if (m == kMotor) {
          // Time sharing: the share s of the cycles on air, the rest firing, at the same torque.
          fuel = (1.0 - s) * st.conventional_fuel;
          ok = ok && (s >= 1.0 || st.conventional_ok);
          if (s > 0.0) {
            eval = kMotor;
            scale = s;
          }
        } else {
          ok = false;
        }
        eval_torque = torque;
        break;
      case PneumaticStage::kBraking:
        if (m == kConventional) {
          torque = std::max(st.demand, -friction);  // fuel cut-off: the engine drags
        } else if (m == kPump) {
          torque = s * st.demand;  // the pump's share of the braking demand
          eval = kPump;
          scale = 1.0;
          eval_torque = torque;
        } else {
          ok = false;
        }
        break;
    }
    if (st.kind == PneumaticStage::kTraction || st.kind == PneumaticStage::kBraking) {
      // The gearbox carries what the engine delivers beyond its own acceleration; the brakes
      // take the difference to the wheels' demand (>= 0, as torque >= demand).
      const double input = torque - st.inertia_torque;
      const double out = input > 0.0 ? input * st.ratio * eta : input * st.ratio / eta;
      brake = (out - t_w) * w_w;
      gearbox_loss = input * st.gearbox_speed - out * w_w;
      clutch_loss = input * (st.engine_speed - st.gearbox_speed);
      inertia = st.inertia_torque * st.gearbox_speed;
    }
    op.feasible(i) = ok;
    op.engine_speed(i) = st.engine_speed;
    op.engine_torque(i) = torque;
    op.fuel_rate(i) = fuel;
    op.eval_mode(i) = eval;
    op.eval_torque(i) = eval_torque;
    op.air_scale(i) = scale;
    op.friction_brake_power(i) = brake;
    op.gearbox_loss(i) = gearbox_loss;
    op.clutch_loss(i) = clutch_loss;
    op.inertia_power(i) = inertia;
    op.engine_on(i) = st.engine_speed > 0.0 ? 1.0 : 0.0;
  }
}

void PneumaticHybridModel::PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                                        double* stage_values) const {
  const Eigen::Index n = static_cast<Eigen::Index>(inputs.size);
  Scratch& s = ThreadLocal<Scratch>();
  PneumaticOperation& op = s.op;
  Operate(stage.k, inputs.u[0], inputs.u[1], n, op);
  Map(stage_values + kFuel * n, n) = op.fuel_rate * stage.h;
  Map(stage_values + kFeasible * n, n) = op.feasible.cast<double>();
  Map(stage_values + kEvalMode * n, n) = op.eval_mode;
  Map(stage_values + kEvalTorque * n, n) = op.eval_torque;
  Map(stage_values + kAirScale * n, n) = op.air_scale;
  Map(stage_values + kEngineSpeed * n, n) = op.engine_speed;
}

void PneumaticHybridModel::AirFlow(int k, double h, const double* pressure, Eigen::Index n) const {
  Scratch& s = ThreadLocal<Scratch>();
  const PneumaticStage& st = stages_[static_cast<std::size_t>(k)];
  const ConstMap p(pressure, n);
  // One call for all pairs: the engine evaluates each mode present over its points; -1 (no
  // mode) comes back infeasible with zero flows and is not used.
  engine_.Evaluate(s.mode.head(n), s.speed.head(n), s.torque.head(n), p, s.fuel.head(n),
                   s.air.head(n), s.ok.head(n));
  const models::AirTankParams& tank = params_.tank.params;
  const double start_exergy_per_kg = params_.engine.params.motor_efficiency * gas_rt_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool evaluated = s.mode(i) >= 0.0;
    double flow = evaluated ? s.scale(i) * s.air(i) : 0.0;
    if (st.start && pneumatic_) {
      // The pneumatic motor spins the engine up: start_work of shaft work at e_pm from air of
      // exergy R T ln(p / p_a) per kg (models::AirTank::SpecificExergy), spread over the stage.
      const double ratio = std::max(p(i), 1.01 * tank.ambient_pressure) / tank.ambient_pressure;
      flow -= params_.start_work / (start_exergy_per_kg * std::log(ratio)) / h;
    }
    s.air_total(i) = flow;
    s.feasible[static_cast<std::size_t>(i)] = (!evaluated || s.ok(i)) ? 1 : 0;
  }
}

void PneumaticHybridModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  if (pairs.signals != nullptr) {
    EvaluateSignals(stage, pairs);
    return;
  }
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Reserve(n);
  const int64_t stride = pairs.stage_values_stride;
  const double* fuel = pairs.stage_values + kFuel * stride;
  const double* fixed = pairs.stage_values + kFeasible * stride;
  const double* eval = pairs.stage_values + kEvalMode * stride;
  const double* torque = pairs.stage_values + kEvalTorque * stride;
  const double* scale = pairs.stage_values + kAirScale * stride;
  const double* speed = pairs.stage_values + kEngineSpeed * stride;
  const int32_t* index = pairs.input_index;
  // Gather the per-input values into pair order: the air path depends on the pressure.
  for (Eigen::Index p = 0; p < n; ++p) {
    const int32_t i = index[p];
    s.mode(p) = eval[i];
    s.speed(p) = speed[i];
    s.torque(p) = torque[i];
    s.scale(p) = scale[i];
  }
  const double* pressure = pairs.x[0];
  AirFlow(stage.k, stage.h, pressure, n);
  for (Eigen::Index p = 0; p < n; ++p) {
    const int32_t i = index[p];
    // Isothermal tank: p_k+1 = p_k + h R T m_dot / V (models::AirTank::NextPressure).
    pairs.x_next[0][p] = pressure[p] + stage.h * pressure_per_mass_ * s.air_total(p);
    pairs.cost[p] = fuel[i];
    pairs.feasible[p] = fixed[i] != 0.0 && s.feasible[static_cast<std::size_t>(p)];
  }
}

void PneumaticHybridModel::EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Reserve(n);
  PneumaticOperation& op = s.op;
  Operate(stage.k, pairs.u[0], pairs.u[1], n, op);
  s.mode.head(n) = op.eval_mode;
  s.speed.head(n) = op.engine_speed;
  s.torque.head(n) = op.eval_torque;
  s.scale.head(n) = op.air_scale;
  const double* pressure = pairs.x[0];
  AirFlow(stage.k, stage.h, pressure, n);
  const ConstMap p(pressure, n);
  // The forward run (not the hot loop) takes the tank's own methods, so the trajectory checks
  // the backward sweep's inlined ideal-gas step against models::AirTank.
  const models::AirTank& tank = engine_.tank();
  const Array next = tank.NextPressure(p, s.air_total.head(n), stage.h);
  for (Eigen::Index i = 0; i < n; ++i) {
    pairs.x_next[0][i] = next(i);
    pairs.cost[i] = op.fuel_rate(i) * stage.h;
    pairs.feasible[i] = op.feasible(i) && s.feasible[static_cast<std::size_t>(i)];
  }
  const PneumaticStage& st = stages_[static_cast<std::size_t>(stage.k)];
  const bool standstill = demand_.standstill(stage.k);
  const double wheel_torque = standstill ? 0.0 : demand_.wheel_torque(stage.k);
  const double wheel_speed = standstill ? 0.0 : demand_.wheel_speed(stage.k);
  int c = 0;
  auto put = [&](const auto& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(demand_.vehicle_speed(stage.k));
  put_constant(wheel_torque * wheel_speed);
  put_constant(wheel_torque);
  put_constant(st.gear);
  put(op.engine_speed);
  put(op.engine_torque);
  put(op.engine_torque * op.engine_speed);
  put(op.engine_on);
  put_constant(st.start ? 1.0 : 0.0);
  put(op.fuel_rate);
  put(op.mode);
  put(op.setting);
  put(s.air_total.head(n));
  // The exergy flow into the tank: m_dot R T ln(p / p_a).
  put(s.air_total.head(n) * tank.SpecificExergy(p));
  put(op.friction_brake_power);
  put(op.gearbox_loss);
  put(op.clutch_loss);
  put(op.inertia_power);
}

}  // namespace dpem::problems::detail
