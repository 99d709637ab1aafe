// The cost of a table look-up (models/lookup.hpp): ns per look-up over an array of random
// coordinates inside the table, 1-D and 2-D, on evenly spaced and on uneven axes, against a plain
// scalar loop with std::lower_bound. Prints a Markdown table.
//
//   ./build/release/benchmarks/lookup_benchmark [--repeat R]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "dpem/models/lookup.hpp"

namespace m = dpem::models;

namespace {

int g_repeat = 5;
constexpr int kLookups = 1 << 20;

// The best of R runs of f (the machine is shared), in ns per look-up.
double NsPerLookup(const std::function<double()>& f) {
  double best = INFINITY;
  double sink = 0.0;
  for (int r = 0; r < g_repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    sink += f();
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, s);
  }
  if (sink == 12345.678) std::printf("%g", sink);  // keeps the work
  return best * 1e9 / kLookups;
}

std::vector<double> Points(int n, bool even, std::mt19937_64& rng) {
  std::vector<double> p(static_cast<std::size_t>(n));
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  double x = 0.0;
  for (int i = 0; i < n; ++i) {
    p[static_cast<std::size_t>(i)] = x;
    x += even ? 1.0 : 0.2 + 1.6 * jitter(rng) * jitter(rng) * 2.0;  // steps 0.2 to 3.4
  }
  return p;
}

// The textbook look-up: std::lower_bound for the cell, then the line through it (clamped).
inline double PlainLookup1D(const std::vector<double>& p, const std::vector<double>& y, double x) {
  if (x <= p.front()) return y.front();
  if (x >= p.back()) return y.back();
  const std::size_t i =
      static_cast<std::size_t>(std::lower_bound(p.begin(), p.end(), x) - p.begin()) - 1;
  const double t = (x - p[i]) / (p[i + 1] - p[i]);
  return y[i] + t * (y[i + 1] - y[i]);
}

inline void PlainCell(const std::vector<double>& p, double x, std::size_t* i, double* t) {
  if (x <= p.front()) {
    *i = 0;
    *t = 0.0;
  } else if (x >= p.back()) {
    *i = p.size() - 2;
    *t = 1.0;
  } else {
    *i = static_cast<std::size_t>(std::lower_bound(p.begin(), p.end(), x) - p.begin()) - 1;
    *t = (x - p[*i]) / (p[*i + 1] - p[*i]);
  }
}

inline double PlainLookup2D(const std::vector<double>& px, const std::vector<double>& py,
                            const std::vector<double>& z, double x, double y) {
  std::size_t i, j;
  double t, u;
  PlainCell(px, x, &i, &t);
  PlainCell(py, y, &j, &u);
  const std::size_t ny = py.size();
  return (1.0 - t) * ((1.0 - u) * z[i * ny + j] + u * z[i * ny + j + 1]) +
         t * ((1.0 - u) * z[(i + 1) * ny + j] + u * z[(i + 1) * ny + j + 1]);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      g_repeat = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: lookup_benchmark [--repeat R]\n");
      return 2;
    }
  }
  std::mt19937_64 rng(42);
  std::printf("## Table look-up cost (best of %d runs, %d random look-ups inside the table)\n\n",
              g_repeat, kLookups);
  std::printf(
      "| table | axis | points | Lookup1D/2D over an array, ns | plain scalar lower_bound loop, "
      "ns | plain / helper |\n|---|---|---|---|---|---|\n");
  for (int n : {11, 101, 1001}) {
    for (bool even : {true, false}) {
      const std::vector<double> p = Points(n, even, rng);
      std::vector<double> y(p.size());
      for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.37 * static_cast<double>(i));
      const m::LookupAxis axis(p);
      std::uniform_real_distribution<double> where(p.front(), p.back());
      m::Array x(kLookups), out(kLookups);
      for (Eigen::Index k = 0; k < x.size(); ++k) x(k) = where(rng);
      const double helper = NsPerLookup([&] {
        m::Lookup1D(axis, y.data(), x, out);
        return out(kLookups / 2);
      });
      const double plain = NsPerLookup([&] {
        for (Eigen::Index k = 0; k < x.size(); ++k) out(k) = PlainLookup1D(p, y, x(k));
        return out(kLookups / 2);
      });
      std::printf("| 1-D | %s | %d | %.2f | %.2f | %.2f |\n", axis.is_uniform() ? "even" : "uneven",
                  n, helper, plain, plain / helper);
      std::fflush(stdout);
    }
  }
  for (int n : {11, 41, 201}) {
    for (bool even : {true, false}) {
      const std::vector<double> px = Points(n, even, rng), py = Points(n, even, rng);
      std::vector<double> z(px.size() * py.size());
      for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::cos(0.11 * static_cast<double>(i));
      const m::LookupAxis ax(px), ay(py);
      std::uniform_real_distribution<double> wx(px.front(), px.back()), wy(py.front(), py.back());
      m::Array x(kLookups), y(kLookups), out(kLookups);
      for (Eigen::Index k = 0; k < x.size(); ++k) {
        x(k) = wx(rng);
        y(k) = wy(rng);
      }
      const double helper = NsPerLookup([&] {
        m::Lookup2D(ax, ay, z.data(), x, y, out);
        return out(kLookups / 2);
      });
      const double plain = NsPerLookup([&] {
        for (Eigen::Index k = 0; k < x.size(); ++k) out(k) = PlainLookup2D(px, py, z, x(k), y(k));
        return out(kLookups / 2);
      });
      std::printf("| 2-D | %s | %d x %d | %.2f | %.2f | %.2f |\n",
                  ax.is_uniform() && ay.is_uniform() ? "even" : "uneven", n, n, helper, plain,
                  plain / helper);
      std::fflush(stdout);
    }
  }
  return 0;
}
