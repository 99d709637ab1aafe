function [X, C, I, out] = hev_model(inp, par)
% HEV_MODEL A parallel hybrid, DPM style: state SOC, input the motor torque, exogenous the wheel
% speed W{1} and torque W{2}. Willans engine, a motor of constant efficiency, a battery whose
% open-circuit voltage depends on the SOC. octave/bench/hev_model.hpp is the same model in C++,
% written operation for operation alike, so that both give the same numbers bit for bit.
  w = par.gamma .* inp.W{1};                  % engine and motor speed
  Treq = inp.W{2} ./ par.gamma;               % torque the shaft must deliver
  Tm = inp.U{1};
  Te = Treq - Tm;
  on = Te > 0;                                % fuel cut-off at Te <= 0 (the brakes take the rest)
  Pf = on .* (w .* Te + par.c0 .* w) ./ par.e;
  mf = Pf ./ par.Hl;
  Pm = w .* Tm;
  Pel = (Pm > 0) .* Pm ./ par.eta + (Pm <= 0) .* Pm .* par.eta;
  Uoc = par.U0 + par.U1 .* inp.X{1};
  disc = Uoc .* Uoc - 4 .* par.R .* Pel;
  Ib = (Uoc - sqrt(max(disc, 0))) ./ (2 .* par.R);
  X{1} = inp.X{1} - inp.Ts .* Ib ./ par.Q;
  C{1} = mf .* inp.Ts;
  I = disc < 0 | Te > par.Te_max | abs(Pm) > par.Pm_max;
  out.Te = Te;
  out.Ib = Ib;
  out.mf = mf;
end
