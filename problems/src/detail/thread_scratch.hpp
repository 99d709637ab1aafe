// The models' per-thread scratch: each thread of the DP's parallel loops keeps its own work
// arrays, sized on first use and reused stage after stage, so that the stage loop allocates
// nothing (acados' habit: size the workspace once) and no two threads share a buffer.
#pragma once

#include <Eigen/Core>

namespace dpem::problems::detail {

// The calling thread's own S, default-constructed on its first use (one per thread and type:
// each model file's scratch struct is a type of its own).
template <typename S>
S& ThreadLocal() {
  thread_local S scratch;
  return scratch;
}

// Gives each array (an Eigen vector or a std::vector) n elements where its size differs. A block
// of the same size, the usual case from one call to the next, costs a comparison; the contents
// are not kept.
template <typename... Arrays>
void ResizeEach(Eigen::Index n, Arrays&... arrays) {
  const auto one = [n](auto& a) {
    if (static_cast<Eigen::Index>(a.size()) != n) a.resize(static_cast<decltype(a.size())>(n));
  };
  (one(arrays), ...);
}

// Gives each array at least n elements, keeping a larger one as it is: for buffers read through
// their first n elements only, so that a smaller block after a larger one reallocates nothing.
template <typename... Arrays>
void GrowEach(Eigen::Index n, Arrays&... arrays) {
  const auto one = [n](auto& a) {
    if (static_cast<Eigen::Index>(a.size()) < n) a.resize(static_cast<decltype(a.size())>(n));
  };
  (one(arrays), ...);
}

}  // namespace dpem::problems::detail
