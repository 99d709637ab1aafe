% dpm on the scalar LQ problem x(k+1) = a x + b u, g = q x^2 + r u^2, G = p x^2, against the value
% of the Riccati recursion computed here (independent of dpem): J* = P_0 x0^2.
1;

function [X, C, I, out] = lq_model(inp, par)
  X{1} = par.a .* inp.X{1} + par.b .* inp.U{1};
  C{1} = par.q .* inp.X{1} .* inp.X{1} + par.r .* inp.U{1} .* inp.U{1};
  I = zeros(size(inp.X{1}));
  out.u = inp.U{1};
end

% Two decoupled copies of it: J* = P_0 (x1^2 + x2^2).
function [X, C, I, out] = lq_model2(inp, par)
  X{1} = par.a .* inp.X{1} + par.b .* inp.U{1};
  X{2} = par.a .* inp.X{2} + par.b .* inp.U{2};
  C{1} = par.q .* (inp.X{1} .* inp.X{1} + inp.X{2} .* inp.X{2}) + ...
         par.r .* (inp.U{1} .* inp.U{1} + inp.U{2} .* inp.U{2});
  I = 0;
  out = struct();
end

par = struct('a', 0.9, 'b', 0.5, 'q', 1, 'r', 1, 'p', 2);
N = 15;
x0 = 1;

% Riccati: P_N = p, P_k = q + a^2 P - (a b P)^2 / (r + b^2 P).
P = par.p;
for k = N:-1:1
  gain = par.a * par.b * P / (par.r + par.b^2 * P);
  P = par.q + par.a^2 * P - par.a * par.b * P * gain;
end
exact = P * x0^2;
first_input = -gain * x0;

grd.Nx{1} = 401; grd.Xn{1}.lo = -1.5; grd.Xn{1}.hi = 1.5;
grd.Nu{1} = 1201; grd.Un{1}.lo = -1.5; grd.Un{1}.hi = 1.5;
grd.X0{1} = x0;
prb.N = N; prb.Ts = 1;
options = dpm();
options.Verbose = 'off';
options.MyInf = inf;
nodes = linspace(-1.5, 1.5, 401)';
options.gN{1} = par.p .* nodes .^ 2;
options.UseUmap = 0;  % re-optimize the forward run against the cost-to-go

[res, dyn] = dpm(@lq_model, par, grd, prb, options);

check = @(ok, what) assert(ok, 'test_lq: %s', what);
check(strcmp(res.status, 'optimal'), ['status ' res.status]);
rel = abs(res.cost - exact) / exact;
printf('test_lq: cost %.10g, Riccati %.10g, relative error %.2e\n', res.cost, exact, rel);
check(rel < 2e-3, sprintf('cost %.10g vs Riccati %.10g', res.cost, exact));
% The trajectory's parts add up: J = sum of the stage costs + G(x_N), G interpolated in gN{1}.
total = sum(res.C{1}) + interp1(nodes, options.gN{1}, res.X{1}(end));
check(abs(total - res.cost) < 1e-9 * exact, sprintf('sum of C{1} + G = %.12g vs cost %.12g', total, res.cost));
check(abs(res.U{1}(1) - first_input) < 0.01, sprintf('u_1 %.6g vs %.6g', res.U{1}(1), first_input));
check(isequal(size(res.X{1}), [1, N + 1]) && isequal(size(res.U{1}), [1, N]), 'shapes of X, U');
check(max(abs(res.u - res.U{1})) == 0, 'the signal u is the input');
check(all(res.I == 0), 'I along the trajectory');
% The states follow the model exactly.
check(max(abs(res.X{1}(2:end) - (par.a * res.X{1}(1:end-1) + par.b * res.U{1}))) < 1e-12, 'dynamics');
% dyn.Jo{1}: the cost-to-go at every stage; at N it is G on the nodes, at 1 near P x^2.
check(isequal(size(dyn.Jo{1}), [401, N + 1]), 'size of dyn.Jo{1}');
check(max(abs(dyn.Jo{1}(:, end) - options.gN{1})) == 0, 'dyn.Jo{1} at N');
inner = abs(nodes) <= 1;
check(max(abs(dyn.Jo{1}(inner, 1) - P * nodes(inner) .^ 2)) < 5e-3, 'dyn.Jo{1} at stage 1');

% Maximizing the negated problem gives the same trajectory and the negated value.
neg = par; neg.q = -par.q; neg.r = -par.r;
options_max = options; options_max.Minimize = 0; options_max.gN{1} = -options.gN{1};
res_max = dpm(@lq_model, neg, grd, prb, options_max);
check(abs(res_max.cost + res.cost) < 1e-9 * exact, sprintf('maximize: %.12g', res_max.cost));

% Two states (the level set, the terminal cost on the 2-D grid): the plumbing of X{2}, U{2} and
% dyn.Jo{1}'s shape, on a coarse grid.
g2.Nx = {41, 41}; g2.Xn = {struct('lo', -1.5, 'hi', 1.5), struct('lo', -1.5, 'hi', 1.5)};
g2.Nu = {31, 31}; g2.Un = {struct('lo', -1.5, 'hi', 1.5), struct('lo', -1.5, 'hi', 1.5)};
g2.X0 = {x0, -0.5 * x0};
[n1, n2] = ndgrid(linspace(-1.5, 1.5, 41));
o2 = options;
o2.gN{1} = par.p .* (n1 .^ 2 + n2 .^ 2);
o2.BoundaryMethod = 'LevelSet';
[r2, d2] = dpm(@lq_model2, par, g2, prb, o2);
exact2 = P * (x0^2 + (0.5 * x0)^2);
check(strcmp(r2.status, 'optimal'), ['2 states: status ' r2.status]);
check(abs(r2.cost - exact2) < 3e-2 * exact2, sprintf('2 states: cost %.6g vs %.6g', r2.cost, exact2));
check(max(abs(r2.X{2}(2:end) - (par.a * r2.X{2}(1:end-1) + par.b * r2.U{2}))) < 1e-12, '2 states: dynamics');
check(isequal(size(d2.Jo{1}), [41, 41, N + 1]), '2 states: size of dyn.Jo{1}');
check(max(max(abs(d2.Jo{1}(:, :, end) - o2.gN{1}))) == 0, '2 states: dyn.Jo{1} at N');
printf('test_lq: 2 states, cost %.6g, Riccati %.6g\n', r2.cost, exact2);
printf('test_lq: passed\n');
