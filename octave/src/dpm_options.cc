#include "dpm_options.hpp"

#include <cmath>
#include <vector>

#include "dpm_error.hpp"
#include "mx_values.hpp"

namespace dpem::dpm {

namespace {

// DPM's option names (its current and its older spellings) and dpem's additions.
const std::vector<std::string>& KnownOptions() {
  static const std::vector<std::string> known = {"Waitbar",
                                                 "Verbose",
                                                 "Warnings",
                                                 "SaveMap",
                                                 "MyInf",
                                                 "InfCost",
                                                 "Minimize",
                                                 "InputType",
                                                 "BoundaryMethod",
                                                 "BoundaryLineMethod",
                                                 "UseLine",
                                                 "UseLevelSet",
                                                 "HideWaitbar",
                                                 "FixedGrid",
                                                 "Iter",
                                                 "Tol",
                                                 "gN",
                                                 "UseUmap",
                                                 "FinalConstraint",
                                                 "Interpolation",
                                                 "BlockPairs",
                                                 "ExactFinalStages"};
  return known;
}

dp::Boundary ParseBoundary(const std::string& method, const std::string& name) {
  // DPM's spellings, and dpem's (the command line's and Python's) for the same values.
  if (method == "none") return dp::Boundary::kNone;
  if (method == "Line" || method == "line") return dp::Boundary::kLine;
  if (method == "LevelSet" || method == "levelset") return dp::Boundary::kLevelSet;
  throw DpmError(name + ": expected 'none', 'Line' or 'LevelSet', got '" + method + "'");
}

template <class E>
E ParseSpelling(const mxArray* value, const std::string& name) {
  const std::string s = Text(value, name);
  const std::optional<E> e = dp::FromString<E>(s);
  if (!e) throw DpmError(name + ": expected " + dp::Choices<E>() + ", got '" + s + "'");
  return *e;
}

}  // namespace

MxPtr DefaultOptions() {
  StructBuilder o;
  o.Set("Waitbar", String("off"));
  o.Set("Verbose", String("on"));
  o.Set("Warnings", String("on"));
  o.Set("SaveMap", String("on"));
  o.Set("MyInf", Double(1e4));
  o.Set("Minimize", Double(1.0));
  o.Set("BoundaryMethod", String("none"));
  return o.Release();
}

DpmOptions ParseOptions(const mxArray* value) {
  // [] stands for DPM's defaults.
  const MxPtr defaults = DefaultOptions();
  const mxArray* o = value != nullptr && mxIsEmpty(value) && !mxIsStruct(value)
                         ? defaults.get()
                         : Struct(value, "options");
  RejectUnknownFields(o, "options", KnownOptions(), "unsupported option");
  const auto has = [&](const char* f) { return HasField(o, f); };
  const auto get = [&](const char* f) { return GetField(o, f); };
  const auto name = [](const char* f) { return std::string("options.") + f; };

  DpmOptions d;
  dp::Options& s = d.solver;
  // One thread: the model is Octave or MATLAB code, whose interpreter runs on the calling thread
  // only.
  s.num_threads = 1;
  // DPM's MyInf (1e4 unless given); InfCost is its older name.
  s.infeasible_cost = 1e4;
  if (has("InfCost")) s.infeasible_cost = Scalar(get("InfCost"), name("InfCost"), true);
  if (has("MyInf")) s.infeasible_cost = Scalar(get("MyInf"), name("MyInf"), true);
  if (!(s.infeasible_cost > 0.0)) {
    throw DpmError("options.MyInf: expected a positive number (or inf), got " +
                   Number(s.infeasible_cost));
  }
  if (has("Waitbar")) d.waitbar = Switch(get("Waitbar"), name("Waitbar"));
  if (has("HideWaitbar")) d.waitbar = !Switch(get("HideWaitbar"), name("HideWaitbar"));
  if (has("Verbose")) d.verbose = Switch(get("Verbose"), name("Verbose"));
  if (has("Warnings")) d.warnings = Switch(get("Warnings"), name("Warnings"));
  if (has("SaveMap")) d.save_map = Switch(get("SaveMap"), name("SaveMap"));
  if (has("Minimize")) s.maximize = !Switch(get("Minimize"), name("Minimize"));
  if (has("InputType")) d.input_type = Text(get("InputType"), name("InputType"));

  // The boundary method: BoundaryMethod, else DPM's older switches.
  s.boundary = dp::Boundary::kNone;
  if (has("UseLine") && Switch(get("UseLine"), name("UseLine"))) s.boundary = dp::Boundary::kLine;
  if (has("UseLevelSet") && Switch(get("UseLevelSet"), name("UseLevelSet"))) {
    s.boundary = dp::Boundary::kLevelSet;
  }
  if (has("BoundaryLineMethod")) {
    s.boundary = ParseBoundary(Text(get("BoundaryLineMethod"), name("BoundaryLineMethod")),
                               name("BoundaryLineMethod"));
  }
  if (has("BoundaryMethod")) {
    s.boundary =
        ParseBoundary(Text(get("BoundaryMethod"), name("BoundaryMethod")), name("BoundaryMethod"));
  }
  if (has("FixedGrid")) s.respace_between_lines = !Switch(get("FixedGrid"), name("FixedGrid"));
  if (has("Iter")) s.line_max_iterations = Count(get("Iter"), name("Iter"));
  if (has("Tol")) {
    const double tol = Scalar(get("Tol"), name("Tol"));
    if (!(tol > 0.0)) throw DpmError("options.Tol: expected a positive number");
    d.line_tolerance_absolute = tol;
  }
  if (has("gN")) {
    const std::vector<const mxArray*> g = Cells(get("gN"), name("gN"));
    if (g.empty()) throw DpmError("options.gN: expected {cost matrix}, got an empty cell");
    if (g.size() > 1) throw DpmError("options.gN: one cost (gN{1}) is supported, got more");
    if (!IsRealArray(g[0])) throw DpmError("options.gN{1}: expected a real array");
    // Any values: an infinite node cost is a way to forbid a final node.
    d.terminal_cost = Vector(g[0], "options.gN{1}", -1, true);
    d.has_terminal_cost = true;
  }

  // DPM's forward simulation interpolates the optimal input map (UseUmap) except with the level
  // set, which re-optimizes against the cost-to-go; dpem re-optimizes always unless told.
  bool use_umap = s.boundary != dp::Boundary::kLevelSet;
  if (has("UseUmap")) use_umap = Switch(get("UseUmap"), name("UseUmap"));
  s.forward = use_umap ? dp::ForwardMode::kInterpolatePolicy : dp::ForwardMode::kReoptimize;
  // DPM knows no exact final stages; dpem's default (2) is one option away.
  s.exact_final_stages = 0;
  if (has("ExactFinalStages")) {
    const double v = Scalar(get("ExactFinalStages"), name("ExactFinalStages"));
    if (v < 0 || v > 3 || v != std::floor(v)) {
      throw DpmError("options.ExactFinalStages: expected 0, 1, 2 or 3, got " + Number(v));
    }
    s.exact_final_stages = static_cast<int>(v);
  }
  // DPM sets J_N on the nodes (MyInf outside the final box); the boundary line handles the box
  // continuously in DPM as in dpem.
  s.final_constraint = s.boundary == dp::Boundary::kLine ? dp::FinalConstraint::kContinuous
                                                         : dp::FinalConstraint::kNodes;
  if (has("FinalConstraint")) {
    s.final_constraint =
        ParseSpelling<dp::FinalConstraint>(get("FinalConstraint"), name("FinalConstraint"));
  }
  if (has("Interpolation")) {
    s.interpolation = ParseSpelling<dp::Interpolation>(get("Interpolation"), name("Interpolation"));
  }
  if (has("BlockPairs")) {
    const mxArray* v = get("BlockPairs");
    d.block_pairs = Scalar(v, name("BlockPairs")) == 0.0 ? 0 : Count(v, name("BlockPairs"));
  }
  s.store_cost_to_go = d.save_map;
  return d;
}

}  // namespace dpem::dpm
