% A parallel-HEV-like model written in Octave (octave/bench/hev_model.m) gives, through dpm, the
% result of the same model in C++ (octave/bench/hev_model.hpp) through dp::Solve, printed by
% dpem_octave_hev_reference: to 1e-12, for each boundary method.
1;

function r = reference(boundary, nx, nu, stages)
  exe = getenv('DPEM_OCTAVE_HEV_REFERENCE');
  assert(~isempty(exe), 'test_hev: DPEM_OCTAVE_HEV_REFERENCE is not set (run through ctest)');
  [rc, text] = system(sprintf('"%s" %s %d %d %d', exe, boundary, nx, nu, stages));
  assert(rc == 0, 'test_hev: the C++ reference failed: %s', text);
  r = struct();
  lines = strsplit(strtrim(text), "\n");
  for i = 1:numel(lines)
    [key, rest] = strtok(lines{i});
    if any(strcmp(key, {'status'}))
      r.(key) = strtrim(rest);
    else
      r.(key) = sscanf(rest, '%g')';
    end
  end
end

function check_close(a, b, what)
  err = max(abs(a(:) - b(:)) ./ max(1, abs(b(:))));
  assert(isequal(size(a(:)), size(b(:))) && err <= 1e-12, ...
         'test_hev: %s differs from C++ by %.3g', what, err);
end

nx = 81; nu = 61; stages = 120;
par = hev_parameters();
grd.Nx{1} = nx; grd.Xn{1}.lo = 0.4; grd.Xn{1}.hi = 0.8;
grd.Nu{1} = nu; grd.Un{1}.lo = -100; grd.Un{1}.hi = 100;
grd.X0{1} = 0.6;
grd.XN{1}.lo = 0.6; grd.XN{1}.hi = 0.62;

for method = {'none', 'Line', 'LevelSet'}
  ref = reference(lower(method{1}), nx, nu, stages);
  assert(strcmp(ref.status, 'optimal'), 'test_hev: C++ status %s', ref.status);
  prb = struct('N', stages, 'Ts', 1);
  prb.W{1} = ref.w1;
  prb.W{2} = ref.w2;
  options = dpm();
  options.Verbose = 'off';
  options.BoundaryMethod = method{1};
  res = dpm(@hev_model, par, grd, prb, options);
  assert(strcmp(res.status, 'optimal'), 'test_hev: %s: status %s', method{1}, res.status);
  check_close(res.cost, ref.cost, [method{1} ': cost']);
  check_close(res.X{1}, ref.x, [method{1} ': X{1}']);
  check_close(res.U{1}, ref.u, [method{1} ': U{1}']);
  check_close(res.C{1}, ref.c, [method{1} ': C{1}']);
  % The signals along the trajectory are the model's at the trajectory's (x, u).
  check_close(res.mf, res.C{1}, [method{1} ': signal mf vs C{1}']);
  assert(all(res.I == 0), 'test_hev: %s: I along the trajectory', method{1});
  if strcmp(method{1}, 'none')
    % The split model (input-only parts once per input combination) gives the same numbers.
    split = dpm(@hev_model_split, par, grd, prb, options);
    assert(split.cost == res.cost && isequal(split.X{1}, res.X{1}) && isequal(split.mf, res.mf), ...
           'test_hev: hev_model_split.m differs from hev_model.m');
  end
  printf('test_hev: %-8s cost %.15g (C++ %.15g), %d model calls, %.3f s in the model of %.3f s\n', ...
         method{1}, res.cost, ref.cost, res.stats.model_calls, res.stats.model_seconds, ...
         res.stats.solve_seconds);
end
printf('test_hev: passed\n');
