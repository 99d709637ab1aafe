% Where the time of a dpm solve goes with a model written in Octave: the parallel-HEV-like model
% (hev_model.m, and hev_model_split.m with its input-only part once per input combination)
% through dpm, against the same model in C++ (hev_model.hpp) through dp::Solve.
%
%   DPEM_OCTAVE_HEV_REFERENCE=build/tests/octave/dpem_octave_hev_reference \
%     octave-cli --no-init-file --path build/octave --path octave/bench octave/bench/hev_share.m
%
% Optional: NX, NU, STAGES, REPEAT in the environment (201, 201, 600, 3). Prints a table; each
% figure is the fastest of REPEAT runs. "model s" is the time inside mexCallMATLAB: the model and
% Octave's conversion of its arguments and results between mxArrays and Octave values. "dpem s"
% is the rest of the solve; the adapter's copies of the pairs into mxArrays and of the outputs
% back ("copies s") are part of it.
1;

function v = env_number(name, default)
  s = getenv(name);
  if isempty(s)
    v = default;
  else
    v = str2double(s);
  end
end

function r = reference(exe, nx, nu, stages, threads)
  [rc, text] = system(sprintf('"%s" none %d %d %d %d', exe, nx, nu, stages, threads));
  assert(rc == 0, 'hev_share: the C++ reference failed: %s', text);
  r = struct();
  for line = strsplit(strtrim(text), "\n")
    [key, rest] = strtok(line{1});
    r.(key) = strtrim(rest);
  end
  r.seconds = str2double(r.seconds);
  r.cost = str2double(r.cost);
  r.w1 = sscanf(r.w1, '%g')';
  r.w2 = sscanf(r.w2, '%g')';
end

exe = getenv('DPEM_OCTAVE_HEV_REFERENCE');
assert(~isempty(exe), 'hev_share: set DPEM_OCTAVE_HEV_REFERENCE to the built dpem_octave_hev_reference');
nx = env_number('NX', 201); nu = env_number('NU', 201); stages = env_number('STAGES', 600);
repeat = env_number('REPEAT', 3);

par = hev_parameters();
grd.Nx{1} = nx; grd.Xn{1}.lo = 0.4; grd.Xn{1}.hi = 0.8;
grd.Nu{1} = nu; grd.Un{1}.lo = -100; grd.Un{1}.hi = 100;
grd.X0{1} = 0.6;
grd.XN{1}.lo = 0.6; grd.XN{1}.hi = 0.62;
ref1 = reference(exe, nx, nu, stages, 1);
prb = struct('N', stages, 'Ts', 1);
prb.W = {ref1.w1, ref1.w2};
options = dpm();
options.Verbose = 'off';

printf('hev_share: %d SOC x %d torque points, %d stages (%d pairs per stage), best of %d\n', ...
       nx, nu, stages, nx * nu, repeat);
printf('%-40s %9s %9s %9s %9s %7s %8s\n', 'variant', 'total s', 'model s', 'dpem s', 'copies s', ...
       'model %', 'calls');
% BlockPairs: (x, u) pairs per model call; 0 is one call per stage over all pairs, as DPM does.
variants = {'hev_model.m, one call per stage', @hev_model, 0;
            'hev_model.m, BlockPairs 2048', @hev_model, 2048;
            'hev_model.m, BlockPairs 8192 (default)', @hev_model, 8192;
            'hev_model.m, BlockPairs 32768', @hev_model, 32768;
            'hev_model_split.m, one call per stage', @hev_model_split, 0;
            'hev_model_split.m, BlockPairs 8192', @hev_model_split, 8192};
for i = 1:rows(variants)
  o = options;
  o.BlockPairs = variants{i, 3};
  best = [];
  for r = 1:repeat
    res = dpm(variants{i, 2}, par, grd, prb, o);
    if isempty(best) || res.stats.solve_seconds < best.solve_seconds
      best = res.stats;
    end
  end
  assert(abs(res.cost - ref1.cost) <= 1e-12 * ref1.cost, 'hev_share: %s: cost %.17g vs C++ %.17g', ...
         variants{i, 1}, res.cost, ref1.cost);
  printf('%-40s %9.3f %9.3f %9.3f %9.3f %7.1f %8d\n', variants{i, 1}, best.solve_seconds, ...
         best.model_seconds, best.solve_seconds - best.model_seconds, best.convert_seconds, ...
         100 * best.model_seconds / best.solve_seconds, best.model_calls);
end
for threads = [1, 2]
  best = inf;
  for r = 1:repeat
    best = min(best, reference(exe, nx, nu, stages, threads).seconds);
  end
  printf('%-40s %9.3f\n', sprintf('C++ hev_model.hpp, %d thread(s)', threads), best);
end
