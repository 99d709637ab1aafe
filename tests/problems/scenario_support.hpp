// What the scenario tests of the ready-made problems share: the reference cycles by name, and the
// check that a bad TOML value stops Build with a ConfigError naming its key.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/cycle_csv.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::test {

// A built-in cycle, or a measured one from the reference data (nullopt when the file is absent).
inline std::optional<models::Cycle> ReferenceCycle(const std::string& name) {
  if (models::IsBuiltinCycle(name)) return models::BuiltinCycle(name);
  const std::filesystem::path file = models::DataFile("cycles/" + name + ".csv");
  if (!std::filesystem::exists(file)) return std::nullopt;
  return models::LoadCycleCsv(file);
}

// Loads `toml` into the named problem and builds it on the NEDC: a ConfigError whose message
// names `key` is expected.
inline void ExpectConfigError(const std::string& problem, const std::string& toml,
                              const std::string& key) {
  auto bad = problems::MakeProblem(problem);
  try {
    bad->Parameters().LoadString(toml, "bad.toml");
    (void)bad->Build(models::NedcCycle(), {});
    ADD_FAILURE() << "no ConfigError for " << toml;
  } catch (const dpem::base::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

}  // namespace dpem::test
