% The front end is the MEX file built from octave/src (dpem_dpm.mex, the source MATLAB builds
% too), not an oct-file left in the folder from before: its errors carry the identifier
% dpem:dpm, and what mexPrintf writes (Waitbar, Verbose) reaches Octave's output.
1;

function [X, C, I] = model(inp, par)
  X{1} = inp.X{1} + inp.U{1};
  C{1} = inp.U{1} .^ 2;
  I = 0;
end

[~, ~, ext] = fileparts(which('dpem_dpm'));
assert(strcmp(ext, '.mex'), 'test_mex: dpem_dpm is loaded from a %s file, expected .mex', ext);

N = 5;
grd.Nx{1} = 11; grd.Xn{1}.lo = 0; grd.Xn{1}.hi = 1;
grd.Nu{1} = 6; grd.Un{1}.lo = 0; grd.Un{1}.hi = 0.5;
grd.X0{1} = 0;
grd.XN{1}.lo = 1; grd.XN{1}.hi = 1;
prb.N = N; prb.Ts = 1;
options = dpm();

% The error's identifier and its message, which names the field.
g = grd; g.Nxx = 1;
try
  dpm(@model, [], g, prb, options);
  error('test_mex: no error for grd.Nxx');
catch err
  assert(strcmp(err.identifier, 'dpem:dpm'), 'test_mex: identifier %s', err.identifier);
  assert(~isempty(strfind(err.message, 'grd.Nxx')), 'test_mex: message %s', err.message);
end

% Verbose (dpm()'s default): the sweep's deciles and the summary line.
text = evalc('res = dpm(@model, [], grd, prb, options);');
assert(strcmp(res.status, 'optimal'), 'test_mex: %s', res.status);
assert(~isempty(strfind(text, 'dpm: backward sweep 100 %')), 'test_mex: Verbose printed "%s"', text);
assert(~isempty(strfind(text, 'dpm: optimal, cost')), 'test_mex: Verbose printed "%s"', text);

% Waitbar: a text bar that ends full.
options.Verbose = 'off';
options.Waitbar = 'on';
text = evalc('res = dpm(@model, [], grd, prb, options);');
assert(~isempty(strfind(text, sprintf('dpm: backward [%s] %d/%d', repmat('#', 1, 40), N, N))), ...
       'test_mex: Waitbar printed "%s"', text);

% Many solves in one session, each creating its arrays per model call, give the same result.
options.Waitbar = 'off';
for i = 1:20
  again = dpm(@model, [], grd, prb, options);
end
assert(isequal(again.X, res.X) && again.cost == res.cost, 'test_mex: repeated solves differ');
printf('test_mex: passed\n');
