// The architectures that controllers are written for, as problems declare them
// (PowertrainProblem::Traits) and controllers require them (controllers::ControllerNeeds): a
// rule-based strategy depends on how engine, machines and wheels are coupled, which the states and
// signals alone do not tell.
#pragma once

namespace dpem::problems::traits {

// Engine and electric machine drive the wheels through one gearbox (torque addition): electric
// launch and load-point shifting apply.
inline constexpr const char* kParallelDrivetrain = "parallel_drivetrain";
// An engine-generator set feeds an electric bus decoupled from the wheels: thermostat and power
// follower apply.
inline constexpr const char* kGenset = "genset";

}  // namespace dpem::problems::traits
