function varargout = dpm(varargin)
%DPM Deterministic dynamic programming with the calling convention of ETH's DPM, solved by dpem.
%   OPTIONS = DPM() returns DPM's default options.
%   [RES, DYN] = DPM(@MODEL, PAR, GRD, PRB, OPTIONS) solves the problem; RES holds X{i}, U{j},
%   C{1}, I and the model's signals along the optimal trajectory, DYN the cost-to-go maps.
%   The work is done by the MEX file dpem_dpm; see dpem's README, section "From MATLAB/Octave",
%   for the fields, the options and where dpem differs from DPM.
  [varargout{1:max(nargout, 1)}] = dpem_dpm(varargin{:});
end
