// The per-pair work of a SOC-dependent battery at one state, once its OCV and resistances are
// known (the node values): the current from the quadratic, the current limits and the next SOC,
// over the input combinations of one state group.
#pragma once

#include <cstdint>

#include "dpem/models/battery.hpp"

namespace dpem::problems::detail {

// For combinations j = 0 .. n - 1 at state `soc` (OCV `ocv`, resistances r_dis and r_chg):
// soc_next[j], cost[j] = fuel[j] and feasible[j] = combination_ok[j] and the battery allows
// power[j]. The operations are those of models::Battery::Current (scalar overload) then SocRate
// and soc + h dSOC/dt, in their order, so the numbers are bitwise theirs: the discharge
// resistance when delivering power, I = (U - sqrt(U^2 - 4 R P)) (0.5 / R) (P / U where R = 0),
// the current of maximum power U / (2 R) where there is no root, the current limits, the
// coulombic efficiency on charging currents, dSOC/dt = I_eff (-1 / Q_0).
void SocGroup(const models::BatteryParameters& b, double h, double soc, double ocv, double r_dis,
              double r_chg, const double* power, const double* fuel, const uint8_t* combination_ok,
              int64_t n, double* soc_next, double* cost, uint8_t* feasible);

}  // namespace dpem::problems::detail
