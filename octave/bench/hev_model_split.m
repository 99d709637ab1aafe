function [X, C, I, out] = hev_model_split(inp, par)
% HEV_MODEL_SPLIT hev_model.m with what depends on the input only (engine, motor) computed once
% per input combination: dpm gives the pairs as arrays of one column per state, the input
% combinations running down each column, so inp.U{1}(:, 1) holds every combination once and
% Octave broadcasts the rest. The same operations on the same values: the same numbers as
% hev_model.m, bit for bit.
  w = par.gamma .* inp.W{1};
  Treq = inp.W{2} ./ par.gamma;
  Tm = inp.U{1}(:, 1);
  Te = Treq - Tm;
  on = Te > 0;
  Pf = on .* (w .* Te + par.c0 .* w) ./ par.e;
  mf = Pf ./ par.Hl;
  Pm = w .* Tm;
  Pel = (Pm > 0) .* Pm ./ par.eta + (Pm <= 0) .* Pm .* par.eta;
  Uoc = par.U0 + par.U1 .* inp.X{1};
  disc = Uoc .* Uoc - 4 .* par.R .* Pel;
  Ib = (Uoc - sqrt(max(disc, 0))) ./ (2 .* par.R);
  X{1} = inp.X{1} - inp.Ts .* Ib ./ par.Q;
  per_state = ones(1, size(inp.X{1}, 2));  % a row of ones, one per state of the set
  C{1} = (mf .* inp.Ts) * per_state;
  I = disc < 0 | (Te > par.Te_max | abs(Pm) > par.Pm_max);
  out.Te = Te * per_state;
  out.Ib = Ib;
  out.mf = mf * per_state;
end
