#include "dpem/sdp/output.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dpem/base/atomic_file.hpp"
#include "dpem/base/json_number.hpp"
#include "dpem/problems/output.hpp"
#include "dpem/problems/summary.hpp"
#include "dpem/version.hpp"

namespace dpem::sdp {

std::string PolicyCsv(const SdpPolicy& p) {
  std::ostringstream out;
  out.precision(12);
  out << "driver_state,speed_mps,acceleration_mps2,wheel_power_w,soc";
  for (const std::string& name : p.inputs.names()) out << ',' << name;
  out << ",value,expected_after\n";
  std::vector<double> u(static_cast<std::size_t>(p.inputs.dims()));
  for (int s = 0; s < p.num_driver_states(); ++s) {
    const DriverState& st = p.driver.state(s);
    for (int i = 0; i < p.num_soc(); ++i) {
      out << s << ',' << st.speed << ',' << st.acceleration << ',' << st.wheel_power << ','
          << p.soc_axis[i];
      const int32_t c = p.Combination(i, s);
      if (c != SdpPolicy::kNoInput) p.inputs.CombinationValues(c, u.data());
      for (double v : u) {
        out << ',';
        if (c != SdpPolicy::kNoInput) out << v;
      }
      out << ',' << p.values(i, s) << ',' << p.expected(i, s) << '\n';
    }
  }
  return out.str();
}

std::string DriverStatesCsv(const DriverModel& d) {
  std::ostringstream out;
  out.precision(12);
  out << "driver_state,standstill,speed_bin,feature_bin,speed_mps,acceleration_mps2,wheel_power_w,"
         "grade_rad,visits,observed_successor\n";
  for (int s = 0; s < d.num_states(); ++s) {
    const DriverState& st = d.state(s);
    out << s << ',' << (st.standstill() ? 1 : 0) << ',' << st.speed_bin << ',' << st.feature_bin
        << ',' << st.speed << ',' << st.acceleration << ',' << st.wheel_power << ',' << st.grade
        << ',' << st.visits << ',' << (d.chain().has_observed_successor(s) ? 1 : 0) << '\n';
  }
  return out.str();
}

std::string TransitionsCsv(const DriverModel& d) {
  std::ostringstream out;
  out.precision(17);
  out << "from,to,count,probability\n";
  const MarkovChain& c = d.chain();
  for (int s = 0; s < c.num_states(); ++s) {
    for (MarkovChain::Matrix::InnerIterator it(c.transition(), s); it; ++it) {
      out << s << ',' << it.col() << ',' << c.counts().coeff(s, it.col()) << ',' << it.value()
          << '\n';
    }
  }
  return out.str();
}

nlohmann::json HistoryJson(const MdpSolution& solution) {
  nlohmann::json h = nlohmann::json::array();
  for (const IterationRecord& r : solution.history) {
    nlohmann::json j = {{"iteration", r.iteration},
                        {"change", base::JsonNumber(r.change)},
                        {"lower", base::JsonNumber(r.lower)},
                        {"upper", base::JsonNumber(r.upper)},
                        {"seconds", r.seconds}};
    if (r.policy_changes >= 0) j["policy_changes"] = r.policy_changes;
    if (r.linear_iterations > 0) {
      j["linear_residual"] = base::JsonNumber(r.linear_residual);
      j["linear_iterations"] = r.linear_iterations;
      j["factor_nonzeros"] = r.factor_nonzeros;
      j["linear_seconds"] = r.linear_seconds;
    }
    h.push_back(j);
  }
  return h;
}

nlohmann::json StatisticsJson(const SdpResult& r) {
  const SdpTrainOptions& o = r.options;
  const SdpSettings& st = o.problem;
  nlohmann::json j;
  j["schema_version"] = problems::kSummarySchemaVersion;
  j["dpem_version"] = kVersion;
  j["status"] = ToString(r.solution.status);
  j["message"] = r.solution.message;
  j["method"] = r.solution.method;
  j["criterion"] = ToString(st.criterion);
  j["discount"] =
      st.criterion == Criterion::kDiscounted ? nlohmann::json(st.discount) : nlohmann::json();
  j["training_cycles"] = r.training_cycles;
  j["driver"] = {{"feature", ToString(o.driver.feature)},
                 {"speed_step_mps", o.driver.speed_step},
                 {"acceleration_step_mps2", o.driver.acceleration_step},
                 {"power_step_w", o.driver.power_step},
                 {"wrap", o.driver.wrap},
                 {"states", r.num_driver_states},
                 {"transitions", r.num_chain_transitions}};
  j["soc_points"] = r.soc_points;
  j["input_points"] =
      r.policy ? nlohmann::json(r.policy->inputs.num_combinations()) : nlohmann::json();
  j["states"] = r.num_states;
  j["actions"] = r.num_actions;
  j["stalled_states"] = r.stalled_states;
  j["infeasible_driver_states"] = r.infeasible_driver_states;
  j["average_cost"] = base::JsonNumber(r.solution.average_cost);
  j["iterations"] = r.solution.iterations;
  j["history"] = HistoryJson(r.solution);
  j["build_time_s"] = r.build_seconds;
  j["solve_time_s"] = r.solve_seconds;
  j["mdp_bytes"] = r.mdp_bytes;
  j["threads"] = r.solution.num_threads;
  j["settings"] = {{"soc_target", base::JsonNumber(st.soc_target)},
                   {"soc_value_kg_per_soc", base::JsonNumber(st.soc_value)},
                   {"soc_quadratic_kg", st.soc_quadratic},
                   {"infeasible_cost_kg", st.infeasible_cost},
                   {"tolerance", o.solver.tolerance},
                   {"linear_solver", ToString(o.solver.linear_solver)},
                   {"backend", ToString(o.solver.backend)}};
  return j;
}

void WriteSdpFiles(const std::filesystem::path& dir, const SdpResult& result,
                   const nlohmann::json& extra) {
  if (!result.policy) {
    throw std::invalid_argument("WriteSdpFiles: the result has no policy (" +
                                result.solution.BriefReport() + ")");
  }
  base::WriteFileAtomically(dir / "policy.csv", PolicyCsv(*result.policy));
  base::WriteFileAtomically(dir / "driver_states.csv", DriverStatesCsv(result.policy->driver));
  base::WriteFileAtomically(dir / "transitions.csv", TransitionsCsv(result.policy->driver));
  nlohmann::json stats = StatisticsJson(result);
  stats.update(extra);
  base::WriteFileAtomically(dir / "statistics.json", stats.dump(2) + "\n");
}

}  // namespace dpem::sdp
