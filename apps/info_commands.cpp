// `dpem cycles` and `dpem info`: what is built in.
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "dpem/models/cycle_registry.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/models/data_error.hpp"
#include "run_file.hpp"

namespace dpem::cli {

int RunCycles() {
  std::printf("%-20s %9s %10s %11s %11s  %s\n", "name", "duration", "distance", "max speed",
              "mean speed", "description");
  for (const models::KnownCycle& known : models::KnownCycles()) {
    std::string figures;
    std::error_code ec;
    if (!known.builtin && !std::filesystem::exists(known.File(), ec)) {
      figures = "(absent: " + known.File().string() + ")";
    } else {
      try {
        const models::Cycle c = models::LoadCycle(known.name);
        char line[96];
        std::snprintf(line, sizeof line, "%7.0f s %7.3f km %6.1f km/h %6.1f km/h", c.Duration(),
                      c.Distance() / 1000.0, c.MaxSpeed() * 3.6, c.MeanSpeed() * 3.6);
        figures = line;
      } catch (const models::DataError& e) {
        figures = std::string("(unreadable: ") + e.what() + ")";
      }
    }
    std::printf("%-20s %-44s  %s\n%22ssource: %s; licence: %s\n", known.name.c_str(),
                figures.c_str(), known.description.c_str(), "", known.source.c_str(),
                known.licence.c_str());
  }
  std::printf(
      "\nThe traces are read from %s (DPEM_DATA_DIR overrides it). --cycle also takes\n"
      "data:cycles/NAME.csv, a CSV file (columns time or time_s; speed_mps, speed_kmh or "
      "speed_mph;\noptional grade in rad and gear) or a MAT-file (FILE.mat, variables by "
      "convention or\nFILE.mat#speed=V_z,time=T_z; see the README's \"Cycles\").\n",
      models::DataFile("cycles").string().c_str());
  return kOptimal;
}

int RunInfo(const std::string& problem_name, bool run_file) {
  SolveFlags flags;
  flags.problem = problem_name;
  std::unique_ptr<problems::PowertrainProblem> problem = LoadProblem(flags);
  if (run_file) {
    controllers::ControllerSettings settings = RunFileRegistry().DefaultSettings();
    RunValues values;
    values.problem = problem->name();
    std::printf("# dpem %s: %s\n# Edit and run with: dpem run FILE.toml\n\n%s",
                problem->name().c_str(), problem->description().c_str(),
                ResolvedRunToml(values, *problem, problem->CycleFor(""), problem->DefaultOptions(),
                                &settings)
                    .c_str());
    return kOptimal;
  }
  std::printf("# dpem %s: %s\n# Edit and pass back with: dpem solve %s --config FILE.toml\n\n%s",
              problem->name().c_str(), problem->description().c_str(), problem->name().c_str(),
              problem->ConfigToml().c_str());
  return kOptimal;
}

}  // namespace dpem::cli
