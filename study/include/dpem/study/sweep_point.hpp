// One point of a sweep, solved in this process: its row of the sweep's table.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "dpem/study/sweep_plan.hpp"

namespace dpem::study {

// The row of point i: "point", its swept values by key, "status" (dp's, or "error" for a point
// whose parameters were refused), "message", the fuel and SOC-corrected fuel, the final state by
// name, the cost and "seconds". Never throws for the point's own faults: they are its row. With
// `folder`, the point's summary.json, trajectory.csv and run.toml go there too.
// `stop_check` runs between the stages of the point's solves (and controllers' runs): a
// RunStopped it throws ends the point and passes on, as no other fault does.
nlohmann::json SolvePoint(const SweepPlan& plan, int64_t i, int threads,
                          const std::filesystem::path& folder = {},
                          const std::function<void()>& stop_check = {});

// The row's keys that depend on when and where it ran ("seconds"): what a comparison of two
// tables leaves out.
inline constexpr const char* kSweepTimingKey = "seconds";

}  // namespace dpem::study
