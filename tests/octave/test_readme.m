% The README's "From MATLAB/Octave" example runs as printed: its model block is written to the
% file its function names, its script block is run, and the result is checked.
here = fileparts(mfilename('fullpath'));
text = fileread(fullfile(here, '..', '..', 'README.md'));
start = strfind(text, '## From MATLAB/Octave');
assert(numel(start) == 1, 'test_readme: no section "From MATLAB/Octave" in README.md');
section = text(start:end);
next = regexp(section(3:end), '\n## ', 'once');
section = section(1:next + 2);
blocks = regexp(section, '```matlab\n(.*?)```', 'tokens');
assert(numel(blocks) == 2, 'test_readme: expected 2 matlab blocks, found %d', numel(blocks));
folder = tempname();
mkdir(folder);
name = regexp(blocks{1}{1}, 'function[^=]*=\s*(\w+)\(', 'tokens', 'once');
assert(~isempty(name), 'test_readme: the first block is not a function');
unwind_protect
  fid = fopen(fullfile(folder, [name{1} '.m']), 'w');
  fputs(fid, blocks{1}{1});
  fclose(fid);
  addpath(folder);
  eval(blocks{2}{1});
unwind_protect_cleanup
  rmpath(folder);
  confirm_recursive_rmdir(false, 'local');
  rmdir(folder, 's');
end_unwind_protect
assert(strcmp(res.status, 'optimal'), 'test_readme: status %s', res.status);
assert(res.X{1}(end) >= 0.55 - 1e-9 && res.X{1}(end) <= 0.56 + 1e-9, 'test_readme: final SOC %g', res.X{1}(end));
assert(abs(res.cost - sum(res.C{1})) < 1e-12, 'test_readme: cost vs C{1}');
assert(isfield(res, 'Pe') && isfield(dyn, 'B'), 'test_readme: signals or boundary lines missing');
printf('test_readme: passed\n');
