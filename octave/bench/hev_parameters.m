function par = hev_parameters()
% HEV_PARAMETERS The parameters of hev_model.m, the same numbers as HevParameters in hev_model.hpp.
  par.gamma = 3.0;     % gear ratio, wheel to shaft
  par.c0 = 12.0;       % engine friction torque (Nm): friction power c0 w
  par.e = 0.4;         % Willans efficiency
  par.Hl = 42.5e6;     % lower heating value (J/kg)
  par.eta = 0.9;       % motor efficiency, both ways
  par.U0 = 300.0;      % open-circuit voltage U0 + U1 SOC (V)
  par.U1 = 40.0;
  par.R = 0.3;         % internal resistance (Ohm)
  par.Q = 23400.0;     % capacity (C), 6.5 Ah
  par.Te_max = 150.0;  % engine torque limit (Nm)
  par.Pm_max = 30e3;   % motor power limit (W)
end
