% Bad calls give Octave errors that name the field or the stage, and Octave keeps running: every
% case is caught here and its message checked, and a good solve follows at the end.
1;

% x(k+1) = x + u, cost u^2; W{1}(k) = k, so that a model can misbehave at one stage only.
function [X, C, I, out] = good_model(inp, par)
  X{1} = inp.X{1} + inp.U{1};
  C{1} = inp.U{1} .* inp.U{1};
  I = zeros(size(inp.X{1}));
  out.u = inp.U{1};
end

function [X, C, I, out] = bad_model(inp, par)
  [X, C, I, out] = good_model(inp, par);
  if inp.W{1} ~= par.stage
    return;
  end
  switch par.fault
    case 'size'
      X{1} = X{1}(1:end-1);
    case 'error'
      error('my model broke');
    case 'complex'
      C{1} = sqrt(-1 - inp.U{1} .* inp.U{1});
    case 'cost type'
      C = 'cost';
    case 'states'
      X = {X{1}, X{1}};
    case 'signal size'
      out.u = [out.u(:); 1];
    case 'mask size'
      I = [I(:); 0];
  end
end

function X = one_output(inp, par)
  X = {inp.X{1}};
end

function expect_error(f, varargin)
  % f() must fail with a message holding every string of varargin.
  try
    f();
  catch err
    for i = 1:numel(varargin)
      if isempty(strfind(err.message, varargin{i}))
        error('test_bad_calls: the message "%s" does not name "%s"', err.message, varargin{i});
      end
    end
    printf('  ok: %s\n', err.message);
    return;
  end
  error('test_bad_calls: no error where one naming "%s" was expected', varargin{1});
end

N = 6;
grd.Nx{1} = 21; grd.Xn{1}.lo = 0; grd.Xn{1}.hi = 2;
grd.Nu{1} = 11; grd.Un{1}.lo = 0; grd.Un{1}.hi = 0.5;
grd.X0{1} = 0;
grd.XN{1}.lo = 1; grd.XN{1}.hi = 2;
prb.N = N; prb.Ts = 1; prb.W{1} = 1:N;
options = dpm();
options.Verbose = 'off';
par.stage = 3;

printf('test_bad_calls: the fields\n');
g = grd; g.Nxx = 3;
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.Nxx', 'unknown field');
g = rmfield(grd, 'Nu');
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.Nu', 'missing');
g = grd; g.Xn{1}.lo = 3;
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.Xn{1}', 'lo > hi');
g = grd; g.Nx{1} = 2.5;
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.Nx{1}', 'positive integer');
g = grd; g.X0{1} = 5;
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.X0{1}', 'outside');
g = grd; g.XN{1}.lo = 2.5; g.XN{1}.hi = 3;
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.XN{1}', 'outside the grid');
g = grd; g.Un = {};
expect_error(@() dpm(@good_model, par, g, prb, options), 'grd.Un', 'expected 1 entries');
p = prb; p.W{1} = 1:3;
expect_error(@() dpm(@good_model, par, grd, p, options), 'prb.W{1}', 'expected prb.N = 6 values');
p = rmfield(prb, 'Ts');
expect_error(@() dpm(@good_model, par, grd, p, options), 'prb.Ts', 'missing');
p = prb; p.N0 = 2;
expect_error(@() dpm(@good_model, par, grd, p, options), 'prb.N0');
o = options; o.Foo = 1;
expect_error(@() dpm(@good_model, par, grd, prb, o), 'options.Foo', 'unsupported option');
o = options; o.MyInf = 'big';
expect_error(@() dpm(@good_model, par, grd, prb, o), 'options.MyInf', 'real number');
o = options; o.BoundaryMethod = 'Lines';
expect_error(@() dpm(@good_model, par, grd, prb, o), 'options.BoundaryMethod', 'Lines');
o = options; o.InputType = 'cd';
expect_error(@() dpm(@good_model, par, grd, prb, o), 'options.InputType');
o = options; o.gN = {ones(5, 1)};
expect_error(@() dpm(@good_model, par, grd, prb, o), 'options.gN{1}', '21');
expect_error(@() dpm(@good_model, par, grd, prb, 'options'), 'options', 'struct');
expect_error(@() dpm(@good_model, par, grd, prb), 'expected dpm(@model, par, grd, prb, options)');
expect_error(@() dpm(42, par, grd, prb, options), 'model', 'function handle');
expect_error(@() dpm(@one_output, par, grd, prb, options), 'model', 'at least [X, C]');

% options = [] stands for dpm()'s defaults.
res = dpm(@good_model, par, grd, prb, []);
assert(strcmp(res.status, 'optimal'), 'test_bad_calls: options []: %s', res.status);
% An anonymous model that returns three outputs works; one that errors names the stage.
res = dpm(@(inp, par) deal({inp.X{1} + inp.U{1}}, {inp.U{1} .^ 2}, 0), par, grd, prb, options);
assert(strcmp(res.status, 'optimal'), 'test_bad_calls: the anonymous model: %s', res.status);
expect_error(@() dpm(@(i, p) error('anonymous failure'), par, grd, prb, options), ...
             'stage 1', 'anonymous failure');

printf('test_bad_calls: the model\n');
cases = {'size', {'stage 3', 'X{1}', '230 elements', 'expected 231'};
         'error', {'stage 3', 'my model broke'};
         'complex', {'stage 3', 'C{1}', 'complex'};
         'cost type', {'stage 3', 'C', 'cell'};
         'states', {'stage 3', 'X', 'cell of 1'};
         'signal size', {'stage 3', 'out.u'};
         'mask size', {'stage 3', 'I'}};
for i = 1:rows(cases)
  par.fault = cases{i, 1};
  expect_error(@() dpm(@bad_model, par, grd, prb, options), cases{i, 2}{:});
end
% The same faults at the last stage, where the boundary methods evaluate first.
par.stage = N;
for method = {'Line', 'LevelSet'}
  o = options; o.BoundaryMethod = method{1};
  par.fault = 'error';
  expect_error(@() dpm(@bad_model, par, grd, prb, o), sprintf('stage %d', N), 'my model broke');
end

printf('test_bad_calls: the problem\n');
g = grd; g.Un{1}.hi = 0.1;  % 6 steps of at most 0.1 from 0 cannot reach XN.lo = 1
expect_error(@() dpm(@good_model, par, g, prb, options), 'infeasible');

% Octave is still running, and a good call works after all these.
res = dpm(@good_model, par, grd, prb, options);
assert(strcmp(res.status, 'optimal') && abs(res.X{1}(end) - 1) < 1e-12, ...
       'test_bad_calls: the good solve after the errors: %s, x_N %g', res.status, res.X{1}(end));
assert(abs(res.cost - N * (1 / N)^2) < 0.02, 'test_bad_calls: cost %g', res.cost);
printf('test_bad_calls: passed\n');
