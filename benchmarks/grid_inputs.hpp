// Every input combination of a problem's grid as structure-of-arrays input arrays, the form
// Model::PrepareStage takes (what the solver's input table holds), for the floor kernels.
#pragma once

#include <cstdint>
#include <vector>

#include "dpem/dp/problem.hpp"

namespace dpem::bench {

struct GridInputs {
  explicit GridInputs(const dp::Problem& problem)
      : values(static_cast<std::size_t>(problem.inputs.dims()),
               std::vector<double>(static_cast<std::size_t>(problem.inputs.num_combinations()))) {
    std::vector<double> u(values.size());
    for (int64_t c = 0; c < problem.inputs.num_combinations(); ++c) {
      problem.inputs.CombinationValues(c, u.data());
      for (std::size_t j = 0; j < u.size(); ++j) values[j][static_cast<std::size_t>(c)] = u[j];
    }
    for (auto& v : values) pointers.push_back(v.data());
  }
  dp::InputSet set() const {
    return {values.empty() ? 0 : static_cast<int64_t>(values[0].size()), pointers.data()};
  }

  std::vector<std::vector<double>> values;  // [input][combination]
  std::vector<const double*> pointers;
};

}  // namespace dpem::bench
