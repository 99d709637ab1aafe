#include "dpem/dp/distribution.hpp"

#include <stdexcept>

namespace dpem::dp {

std::vector<int64_t> NodeSlabs(int64_t num_nodes, int ranks) {
  if (ranks < 1) throw std::invalid_argument("NodeSlabs: expected at least 1 process");
  std::vector<int64_t> offsets(static_cast<std::size_t>(ranks) + 1);
  // The first num_nodes % ranks slabs take one node more.
  const int64_t base = num_nodes / ranks, extra = num_nodes % ranks;
  for (int r = 0; r < ranks; ++r) {
    offsets[static_cast<std::size_t>(r) + 1] =
        offsets[static_cast<std::size_t>(r)] + base + (r < extra ? 1 : 0);
  }
  return offsets;
}

}  // namespace dpem::dp
